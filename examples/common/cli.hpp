#pragma once
// What every example's command line shares: options read one by one, each value checked as it is
// read (a bad one raises pipedem::input_error naming the option), options kept in a parameter file
// (`--parameters FILE`, pipedem/io/parameter_file.hpp: each `name value` line reads as `--name value`
// at that place, so later options override it), the thread count, the progress line of a
// packing that settles, and the table of an error estimate against a finer run (--check-error).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <pipedem/pipedem.hpp>

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace examples {

class Arguments {
 public:
  Arguments(int argc, char** argv) : words_(argv + (argc > 0 ? 1 : 0), argv + argc) {}
  explicit Arguments(std::vector<std::string> words) : words_(std::move(words)) {}
  /// Moves to the next option; false when none is left. A parameter file is spliced in here.
  bool next() {
    for (;;) {
      if (k_ >= words_.size()) return false;
      key_ = words_[k_++];
      if (key_ != "--parameters") return true;
      const std::string path = value();
      std::vector<std::string> spliced;
      for (const auto& p : pipedem::io::load_parameters(path)) {
        spliced.push_back("--" + p.name);
        spliced.push_back(p.value);
      }
      words_.insert(words_.begin() + static_cast<std::ptrdiff_t>(k_), spliced.begin(), spliced.end());
    }
  }
  const std::string& key() const { return key_; }
  bool is(const char* name) const { return key_ == name; }
  /// The option's value, the next word.
  std::string value() {
    if (k_ >= words_.size()) throw pipedem::input_error(key_, "missing", "a value");
    return words_[k_++];
  }
  /// The option's value as a number (all of it, finite).
  double number() { return pipedem::io::parse_number(key_, value()); }
  /// The option's value as a comma-separated list of numbers (each all of it, finite), not empty.
  std::vector<double> numbers() { return numbers(value()); }
  /// `list` read as the option's comma-separated numbers.
  std::vector<double> numbers(const std::string& list) const {
    std::vector<double> v;
    for (std::size_t a = 0;;) {
      const std::size_t b = std::min(list.find(',', a), list.size());
      v.push_back(pipedem::io::parse_number(key_, list.substr(a, b - a)));
      if (b == list.size()) return v;
      a = b + 1;
    }
  }
  /// The option's value as a whole number in [lo, hi]; `range` says so in the error.
  long long whole(double lo, double hi, const std::string& range) {
    const double v = number();
    if (!(v >= lo && v <= hi && v == std::floor(v))) throw pipedem::input_error(key_, v, range);
    return static_cast<long long>(v);
  }
  /// --seed S: a random seed (the packing's cloud), a whole number that fits 32 bits.
  unsigned seed() { return static_cast<unsigned>(whole(0.0, 4294967295.0, "a whole number in [0, 2^32 - 1]")); }
  /// --threads N: the OpenMP thread count (ignored in a build without OpenMP).
  void threads() {
    [[maybe_unused]] const auto n = whole(1.0, 1e6, "a whole number in [1, 1e6]");
#if defined(_OPENMP)
    omp_set_num_threads(static_cast<int>(n));
#endif
  }
  /// --beam-every N: DEM steps per pipe step, 0 for the automatic choice.
  int beam_every() { return static_cast<int>(whole(0.0, 1e5, "0 (automatic) or a whole number of DEM steps up to 1e5")); }

 private:
  std::vector<std::string> words_;
  std::size_t k_ = 0;
  std::string key_;
};

/// A settle() progress callback printing one overwritten line every `every_s` of simulated time.
inline auto settle_progress(double every_s) {
  return [every_s, shown = -1e300](const pipedem::dem::SettleReport& r) mutable {
    if (r.time_s < shown + every_s) return;
    shown = r.time_s;
    std::printf("\r  settling: t %.3f s, kinetic %.2e, unbalanced %.3f   ", r.time_s, r.kinetic_energy_ratio, r.unbalanced_force_ratio);
    std::fflush(stdout);
  };
}

/// One key number of a run and of the same scene run finer (--check-error).
struct ErrorRow {
  std::string name;
  double here = 0, finer = 0;
};

/// Prints the error estimate: each key number here, in the finer run, and their difference
/// relative to the finer one [%]. `finer` says what the finer run changed; `same_packing` whether
/// both ran on one packing (else the packing's scatter is in the differences too).
inline void print_error_estimate(const std::vector<ErrorRow>& rows, const std::string& finer, bool same_packing = true) {
  std::printf("\nerror estimate against a finer run (%s):\n%-52s %12s %12s %9s\n", finer.c_str(), "", "this run", "finer run", "diff %");
  for (const auto& r : rows) {
    if (r.finer == 0.0)  // no relative difference to a zero (a pipe in compression throughout has no peak tension)
      std::printf("%-52s %12.4e %12.4e %9s\n", r.name.c_str(), r.here, r.finer, r.here == 0.0 ? "0" : "-");
    else
      std::printf("%-52s %12.4e %12.4e %9.3f\n", r.name.c_str(), r.here, r.finer, 100.0 * std::abs(r.here / r.finer - 1.0));
  }
  if (same_packing)
    std::printf("(the packing is the same: the error of the step and the subcycling, not of the grain size; docs/accuracy.md)\n");
  else
    std::printf("(the grains settled again at the finer step: the packing's scatter is in these too; docs/accuracy.md)\n");
}

}  // namespace examples
