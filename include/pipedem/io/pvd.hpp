#pragma once
/// \file
/// \brief The .pvd collection of a VTK series: its frames' files with their simulated times, for
/// ParaView, rewritten atomically after each frame.
#include <filesystem>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "pipedem/io/atomic_file.hpp"
#include "pipedem/io/state_archive.hpp"

namespace pipedem::io {

class PvdCollection {
 public:
  PvdCollection(std::filesystem::path directory, std::string stem) : dir_(std::move(directory)), stem_(std::move(stem)) {}

  /// The next frame's file name, numbered on from every frame written so far.
  std::string next_file() const { return stem_ + "_" + std::to_string(numbered_) + ".vtu"; }
  const std::filesystem::path& directory() const { return dir_; }

  /// Lists a frame just written (next_file()) and rewrites the .pvd.
  void add(double time_s) {
    files_.push_back(next_file());
    times_s_.push_back(time_s);
    ++numbered_;
    AtomicFile pvd(dir_ / (stem_ + ".pvd"));
    auto& o = pvd.stream();
    o.precision(12);
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (std::size_t k = 0; k < files_.size(); ++k) o << "<DataSet timestep=\"" << times_s_[k] << "\" file=\"" << files_[k] << "\"/>\n";
    o << "</Collection>\n</VTKFile>\n";
    pvd.commit();
  }
  std::size_t frames() const { return files_.size(); }
  /// Simulated time of the last frame [s]; -infinity before the first.
  double last_time_s() const { return times_s_.empty() ? -std::numeric_limits<double>::infinity() : times_s_.back(); }

  /// The frames so far, for a checkpoint. Read back for a run that writes into another directory
  /// (a resumed run given a new --out), the list keeps the frames whose files are there, and the
  /// numbering goes on after all of them.
  template <class Archive>
  void state(Archive& ar) {
    ar(files_, times_s_, numbered_);
    if constexpr (std::is_same_v<Archive, StateReader>) {
      std::size_t kept = 0;
      for (std::size_t k = 0; k < files_.size(); ++k)
        if (std::filesystem::exists(dir_ / files_[k])) {
          files_[kept] = files_[k];
          times_s_[kept++] = times_s_[k];
        }
      files_.resize(kept);
      times_s_.resize(kept);
    }
  }

 private:
  std::filesystem::path dir_;
  std::string stem_;
  std::vector<std::string> files_;
  std::vector<double> times_s_;
  std::size_t numbered_ = 0;
};

}  // namespace pipedem::io
