#pragma once
/// \file
/// \brief A CSV table whose header names each column with its unit, rewritten atomically.
#include <filesystem>
#include <initializer_list>
#include <type_traits>
#include <string>
#include <utility>
#include <vector>

#include "pipedem/io/atomic_file.hpp"
#include "pipedem/io/state_archive.hpp"

namespace pipedem::io {

/// \brief Rows kept in memory; write() replaces the file as a whole (AtomicFile), so what was
/// written before stays readable whatever happens later. Rows added since the last write() are
/// written when the table goes out of scope, also while an exception (an instability_error, say)
/// unwinds the run: no observed row is lost.
class CsvTable {
 public:
  CsvTable(std::filesystem::path path, std::vector<std::string> columns_with_units)
      : path_(std::move(path)), columns_(std::move(columns_with_units)) {}
  // one owner per file: a moved-from table has nothing left to write
  CsvTable(const CsvTable&) = delete;
  CsvTable& operator=(const CsvTable&) = delete;
  CsvTable(CsvTable&& o) noexcept
      : path_(std::move(o.path_)), columns_(std::move(o.columns_)), rows_(std::move(o.rows_)), unwritten_(std::exchange(o.unwritten_, false)) {}
  CsvTable& operator=(CsvTable&& o) noexcept {
    path_ = std::move(o.path_);
    columns_ = std::move(o.columns_);
    rows_ = std::move(o.rows_);
    unwritten_ = std::exchange(o.unwritten_, false);
    return *this;
  }
  ~CsvTable() {
    if (!unwritten_) return;
    try {
      write();
    } catch (...) {  // a destructor must not throw; the rows written before stay on disk
    }
  }

  void add(std::initializer_list<double> row) { add(std::vector<double>(row)); }
  void add(const std::vector<double>& row) {
    if (row.size() != columns_.size())
      throw input_error("csv row size", static_cast<double>(row.size()), std::to_string(columns_.size()) + " columns");
    rows_.push_back(row);
    unwritten_ = true;
  }
  std::size_t rows() const { return rows_.size(); }

  /// The rows so far, for a checkpoint: a resumed run's table holds the first run's rows and
  /// writes them with its own, so its file is the one an uninterrupted run writes.
  template <class Archive>
  void state(Archive& ar) {
    ar(rows_);
    if constexpr (std::is_same_v<Archive, StateReader>) unwritten_ = !rows_.empty();
  }

  void write() const {
    AtomicFile f(path_);
    auto& o = f.stream();
    o.precision(10);
    for (std::size_t c = 0; c < columns_.size(); ++c) o << (c ? "," : "") << columns_[c];
    o << '\n';
    for (const auto& r : rows_) {
      for (std::size_t c = 0; c < r.size(); ++c) o << (c ? "," : "") << r[c];
      o << '\n';
    }
    f.commit();
    unwritten_ = false;
  }

 private:
  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
  mutable bool unwritten_ = false;
};

}  // namespace pipedem::io
