#pragma once
/// \file
/// \brief The progress line of long runs: step, simulated time, extra fields, ETA, throughput.
#include <chrono>
#include <cstdio>
#include <string>

namespace pipedem::io {

/// \brief Prints at most every `interval_s` of wall time to stderr: step k/n, simulated time,
/// caller's extra text (e.g. the fault offset), ETA, and particle-steps per second. Standard output
/// is flushed first, so that a log of both streams keeps their order.
class Progress {
 public:
  Progress(std::size_t total_steps, std::size_t particles, double interval_s = 2.0)
      : total_(total_steps), particles_(particles), interval_(interval_s), start_(clock::now()), last_(start_) {}

  void update(std::size_t step, double time_s, const std::string& extra = {}, bool force = false) {
    const auto now = clock::now();
    if (!force && std::chrono::duration<double>(now - last_).count() < interval_) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = step > 0 ? elapsed / static_cast<double>(step) : 0.0;
    const double eta = rate * static_cast<double>(total_ - std::min(step, total_));
    const double ps = elapsed > 0 ? static_cast<double>(step) * static_cast<double>(particles_) / elapsed : 0.0;
    // what the program printed before this line comes before it also where both streams go to
    // one file (stdout is fully buffered there, stderr not)
    std::fflush(stdout);
    std::fprintf(stderr, "step %zu/%zu  t = %.5g s  %s  elapsed %.1f s  ETA %.1f s  %.3g particle-steps/s\n", step,
                 total_, time_s, extra.c_str(), elapsed, eta, ps);
  }
  double elapsed_s() const { return std::chrono::duration<double>(clock::now() - start_).count(); }

 private:
  using clock = std::chrono::steady_clock;
  std::size_t total_, particles_;
  double interval_;
  clock::time_point start_, last_;
};

}  // namespace pipedem::io
