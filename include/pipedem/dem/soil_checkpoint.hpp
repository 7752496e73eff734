#pragma once
/// \file
/// \brief Checkpoints of a soil on its own, without a pipe or a ground movement: a pour or a
/// deposition that can be stopped and resumed. (A coupled run's are Simulator::save_checkpoint.)
#include <filesystem>
#include <string>
#include <typeinfo>
#include <utility>

#include "pipedem/io/checkpoint_file.hpp"

namespace pipedem::dem {

inline constexpr const char* soil_checkpoint_kind = "pipedem-soil-checkpoint 1";

/// \brief Writes the soil's whole evolving state (Soil::state: particles, walls, contact histories,
/// step, time) to `path`, then what `extra(writer)` writes (a settle's report, say). The soil must
/// have taken a step or been prepared. `kind` is the file's first line.
template <class SoilT, class Extra>
void save_checkpoint(const SoilT& soil, const std::filesystem::path& path, Extra&& extra, const std::string& kind = soil_checkpoint_kind) {
  io::write_checkpoint(path, kind, typeid(SoilT).name(), [&](io::StateWriter& w) {
    const_cast<SoilT&>(soil).state(w);  // state() lists the members for both directions; the writer only reads them
    std::forward<Extra>(extra)(w);
  });
}

/// \brief Reads a checkpoint of save_checkpoint() into `soil`, built by the same code (the same
/// composed type; laws and settings come from the code, the state from the file), then what
/// `extra(reader)` reads. The soil then continues the run that wrote it bit for bit.
template <class SoilT, class Extra>
void load_checkpoint(SoilT& soil, const std::filesystem::path& path, Extra&& extra, const std::string& kind = soil_checkpoint_kind) {
  io::read_checkpoint(path, kind, typeid(SoilT).name(), [&](io::StateReader& r) {
    soil.prepare();  // the scene's own set-up first (what the state does not hold), then the state over it
    soil.state(r);
    std::forward<Extra>(extra)(r);
  });
}

/// Whether the file at `path` is a soil checkpoint (and not, say, a coupled run's).
inline bool is_soil_checkpoint(const std::filesystem::path& path) { return io::checkpoint_kind(path) == soil_checkpoint_kind; }

}  // namespace pipedem::dem
