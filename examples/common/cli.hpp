#pragma once
// What every example's command line shares: options read one by one, each value checked as it is
// read (a bad one raises pipedem::input_error naming the option), the thread count, and the
// progress line of a packing that settles.
#include <cmath>
#include <cstdio>
#include <string>

#include <pipedem/pipedem.hpp>

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace examples {

class Arguments {
 public:
  Arguments(int argc, char** argv) : argc_(argc), argv_(argv) {}
  /// Moves to the next option; false when none is left.
  bool next() {
    if (++k_ >= argc_) return false;
    key_ = argv_[k_];
    return true;
  }
  const std::string& key() const { return key_; }
  bool is(const char* name) const { return key_ == name; }
  /// The option's value, the next word.
  std::string value() {
    if (k_ + 1 >= argc_) throw pipedem::input_error(key_, "missing", "a value");
    return argv_[++k_];
  }
  /// The option's value as a number (all of it, finite).
  double number() {
    const std::string v = value();
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(v, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != v.size() || !std::isfinite(x)) throw pipedem::input_error(key_, v, "a finite number");
    return x;
  }
  /// --threads N: the OpenMP thread count (ignored in a build without OpenMP).
  void threads() {
    const double n = number();
    if (!(n >= 1 && n == static_cast<int>(n))) throw pipedem::input_error(key_, n, "a whole number >= 1");
#if defined(_OPENMP)
    omp_set_num_threads(static_cast<int>(n));
#endif
  }

 private:
  int argc_;
  char** argv_;
  int k_ = 0;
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

}  // namespace examples
