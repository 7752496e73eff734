#pragma once
/// \file
/// \brief Particles as VTK XML unstructured grids (.vtu) with a .pvd time collection for ParaView.
#include <filesystem>
#include <string>
#include <vector>

#include "pipedem/dem/particle_set.hpp"
#include "pipedem/io/atomic_file.hpp"
#include "pipedem/io/pvd.hpp"

namespace pipedem::io {

/// \brief One .vtu per frame (points with radius, velocity, spin, |force|, id) and a .pvd listing
/// the frames with their simulated times; both are written atomically.
class VtkSeries : public PvdCollection {
 public:
  VtkSeries(std::filesystem::path directory, std::string stem) : PvdCollection(std::move(directory), std::move(stem)) {}

  void write(const dem::ParticleSet& p, double time_s) {
    const std::string name = next_file();
    {
      AtomicFile f(directory() / name);
      auto& o = f.stream();
      o.precision(9);
      const auto n = p.size();
      o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "<UnstructuredGrid><Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n<PointData>\n";
      scalar(o, "radius_m", n, [&](std::size_t i) { return p.radius_m[static_cast<Eigen::Index>(i)]; });
      scalar(o, "id", n, [&](std::size_t i) { return static_cast<double>(p.id[i]); });
      scalar(o, "force_magnitude_n", n, [&](std::size_t i) { return p.force_n.col(static_cast<Eigen::Index>(i)).norm(); });
      vector(o, "velocity_mps", p.velocity_mps);
      vector(o, "spin_radps", p.spin_radps);
      o << "</PointData>\n<Points>\n";
      vector(o, "position_m", p.position_m);
      o << "</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
      for (std::size_t i = 0; i < n; ++i) o << i << ' ';
      o << "\n</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
      for (std::size_t i = 0; i < n; ++i) o << i + 1 << ' ';
      o << "\n</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
      for (std::size_t i = 0; i < n; ++i) o << "1 ";  // VTK_VERTEX
      o << "\n</DataArray>\n</Cells>\n</Piece></UnstructuredGrid>\n</VTKFile>\n";
      f.commit();
    }
    add(time_s);
  }

 private:
  template <class F>
  static void scalar(std::ofstream& o, const char* name, std::size_t n, F value) {
    o << "<DataArray type=\"Float64\" Name=\"" << name << "\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) o << value(i) << ' ';
    o << "\n</DataArray>\n";
  }
  static void vector(std::ofstream& o, const char* name, const Mat3X& m) {
    o << "<DataArray type=\"Float64\" Name=\"" << name << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (Eigen::Index i = 0; i < m.cols(); ++i) o << m(0, i) << ' ' << m(1, i) << ' ' << m(2, i) << ' ';
    o << "\n</DataArray>\n";
  }
};

}  // namespace pipedem::io
