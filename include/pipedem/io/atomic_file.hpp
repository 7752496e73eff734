#pragma once
/// \file
/// \brief Files written under a temporary name and renamed when complete, so that an interrupted
/// run never leaves half a file behind.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "pipedem/core/errors.hpp"

namespace pipedem::io {

/// \brief An output stream to `path`.tmp that becomes `path` on commit() (rename is atomic on
/// POSIX file systems). Without commit() the temporary is removed and `path` keeps its old content.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path) : path_(std::move(path)), tmp_(path_.string() + ".tmp") {
    if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path());
    out_.open(tmp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw input_error("output file", path_.string(), "a writable path");
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() {
    if (!committed_) {
      out_.close();
      std::error_code ec;
      std::filesystem::remove(tmp_, ec);
    }
  }
  std::ofstream& stream() { return out_; }
  void commit() {
    out_.close();
    if (!out_) throw std::runtime_error("pipedem: writing " + tmp_.string() + " failed");
    std::filesystem::rename(tmp_, path_);
    committed_ = true;
  }

 private:
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace pipedem::io
