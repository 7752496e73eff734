#pragma once
/// \file
/// \brief A CSV table whose header names each column with its unit, rewritten atomically.
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include "pipedem/io/atomic_file.hpp"

namespace pipedem::io {

/// \brief Rows kept in memory; write() replaces the file as a whole (AtomicFile), so what was
/// written before stays readable whatever happens later.
class CsvTable {
 public:
  CsvTable(std::filesystem::path path, std::vector<std::string> columns_with_units)
      : path_(std::move(path)), columns_(std::move(columns_with_units)) {}

  void add(std::initializer_list<double> row) { add(std::vector<double>(row)); }
  void add(const std::vector<double>& row) {
    if (row.size() != columns_.size())
      throw input_error("csv row size", static_cast<double>(row.size()), std::to_string(columns_.size()) + " columns");
    rows_.push_back(row);
  }
  std::size_t rows() const { return rows_.size(); }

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
  }

 private:
  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace pipedem::io
