#pragma once
/// \file
/// \brief Particle forces on the pipe per node (paper 001 figs. 5 and 6) and a per-node
/// force-displacement history (paper 001 fig. 8), as CSV with units in the header.
#include <filesystem>
#include <string>
#include <vector>

#include "pipedem/core/types.hpp"
#include "pipedem/io/csv.hpp"

namespace pipedem::coupling {

/// \brief One row per node: position along the pipe, the particles' force and moment on it (the
/// loads of the last step) and its displacement.
template <class Sim>
void write_pipe_loads(const std::filesystem::path& path, const Sim& sim) {
  io::CsvTable t(path, {"time_s", "node", "x_m", "force_x_n", "force_y_n", "force_z_n", "force_magnitude_n", "moment_x_nm",
                        "moment_y_nm", "moment_z_nm", "u_x_m", "u_y_m", "u_z_m"});
  const auto& m = sim.pipe().model();
  const auto& f = sim.pipe_loads();
  const auto& u = sim.pipe().displacements();
  for (index_t k = 0; k < m.nodes(); ++k) {
    const auto d = static_cast<Eigen::Index>(6 * k);
    t.add({sim.time_s(), static_cast<double>(k), m.nodes_m(0, k), f[d], f[d + 1], f[d + 2], f.template segment<3>(d).norm(), f[d + 3],
           f[d + 4], f[d + 5], u[d], u[d + 1], u[d + 2]});
  }
  t.write();
}

/// \brief Force-displacement histories of chosen nodes: add(sim) appends a row per node, write()
/// replaces the file (atomically, so what was written stays readable).
class NodeHistory {
 public:
  NodeHistory(std::filesystem::path path, std::vector<index_t> nodes)
      : nodes_(std::move(nodes)),
        table_(std::move(path), {"time_s", "ground_m", "node", "u_x_m", "u_y_m", "u_z_m", "force_x_n", "force_y_n", "force_z_n"}) {}
  template <class Sim>
  void add(const Sim& sim) {
    const auto& f = sim.pipe_loads();
    const auto& u = sim.pipe().displacements();
    for (const auto k : nodes_) {
      const auto d = static_cast<Eigen::Index>(6 * k);
      table_.add({sim.time_s(), sim.ground_amount_m(), static_cast<double>(k), u[d], u[d + 1], u[d + 2], f[d], f[d + 1], f[d + 2]});
    }
  }
  void write() const { table_.write(); }
  /// The rows so far, for a checkpoint (io::CsvTable::state).
  template <class Archive>
  void state(Archive& ar) {
    ar(table_);
  }

 private:
  std::vector<index_t> nodes_;
  io::CsvTable table_;
};

}  // namespace pipedem::coupling
