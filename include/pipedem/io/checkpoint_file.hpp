#pragma once
/// \file
/// \brief The envelope of a checkpoint file: a first line naming its kind, the name of the type
/// that wrote it (a checkpoint is read back by the same build into the same composed type), then
/// the state's bytes (io/state_archive.hpp). Written under a temporary name and renamed when
/// complete, so an interrupted write leaves the previous checkpoint whole.
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "pipedem/core/errors.hpp"
#include "pipedem/io/atomic_file.hpp"
#include "pipedem/io/state_archive.hpp"

namespace pipedem::io {

/// Writes a checkpoint of `kind` (one line, no newline in it) by `type` to `path`; `write(writer)`
/// writes the state.
template <class Write>
void write_checkpoint(const std::filesystem::path& path, const std::string& kind, std::string type, Write&& write) {
  AtomicFile f(path);
  auto& o = f.stream();
  o << kind << '\n';
  StateWriter w(o);
  w(type);
  std::forward<Write>(write)(w);
  f.commit();
}

/// The first line of the file at `path` (the kind of a checkpoint), or "" if there is none.
inline std::string checkpoint_kind(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string first;
  if (!in || !std::getline(in, first)) return {};
  return first;
}

/// \brief Reads a checkpoint of write_checkpoint(): `read(reader)` reads the state. Throws
/// input_error naming the file when it cannot be read, is of another kind, was written by another
/// type, or (from the reader) ends early.
template <class Read>
void read_checkpoint(const std::filesystem::path& path, const std::string& kind, const std::string& type, Read&& read) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw input_error("checkpoint", path.string(), "a readable file");
  std::string first;
  if (!std::getline(in, first) || first != kind) throw input_error("checkpoint", path.string(), "a file starting '" + kind + "'");
  StateReader r(in, path.string());
  std::string written_by;
  r(written_by);
  if (written_by != type)
    throw input_error("checkpoint", path.string(), "a checkpoint of the same composed type (it holds " + written_by.substr(0, 120) + ")");
  std::forward<Read>(read)(r);
}

}  // namespace pipedem::io
