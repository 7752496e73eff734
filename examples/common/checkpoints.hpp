#pragma once
// Runs that lose nothing, as every coupled example offers them: `--checkpoint-every S` writes
// <out>/checkpoint.bin every S seconds of simulated time (replacing it), SIGINT or SIGTERM ends the
// run at the end of a step with that checkpoint and the outputs so far written (exit code 128 + the
// signal's number), and `--resume FILE` continues from such a checkpoint, the scene built from the
// same options and packing (the state comes from the file). The checkpoint also holds what the
// program's observer keeps (its series so far, its peaks, its frames' list: track()), so a resumed
// run writes the outputs an uninterrupted one writes, whichever --out it is given.
#include <cstdio>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <pipedem/pipedem.hpp>

#include "cli.hpp"

namespace examples {

struct CheckpointOptions {
  double every_s = 0.0;  ///< simulated time between checkpoints [s]; 0: none but the one a stop signal writes
  std::string resume;    ///< a checkpoint to continue from; empty: start afresh

  /// Reads --checkpoint-every or --resume if `args` is at one; false for any other option.
  bool read(Arguments& args) {
    if (args.is("--checkpoint-every")) {
      every_s = args.number();
      pipedem::check::non_negative("--checkpoint-every", every_s);
    } else if (args.is("--resume")) {
      resume = args.value();
    } else {
      return false;
    }
    return true;
  }
};

/// One run's checkpoints: made after the Simulator is set up (it loads the checkpoint asked for and
/// installs the stop handlers), told what the observer keeps (track), given every observed state,
/// asked after run_until() whether a signal stopped the run.
template <class Sim>
class Checkpoints {
 public:
  /// `path`: where the checkpoints go (<out>/checkpoint.bin, or one per case of a program that runs several).
  Checkpoints(Sim& sim, const CheckpointOptions& o, std::string path) : every_s_(o.every_s), path_(std::move(path)), resume_(o.resume) {
    if (!o.resume.empty()) {
      sim.load_checkpoint(o.resume, [&](pipedem::io::StateReader& r) { r(observer_); });
      std::printf("resumed from %s at step %zu, t = %.6g s\n", o.resume.c_str(), sim.soil.step_count(), sim.time_s());
    }
    pipedem::io::install_stop_handlers();
    next_s_ = sim.time_s() + every_s_;
  }
  /// \brief What the observer keeps from one state to the next (series, peaks, counters, frames):
  /// written with every checkpoint, and read back here in a resumed run (call once, before the run,
  /// with the objects initialised as a fresh run has them).
  template <class... T>
  void track(T&... state) {
    write_ = [&state...](pipedem::io::StateWriter& w) { w(state...); };
    if (resume_.empty()) return;
    std::istringstream in(std::string(observer_.begin(), observer_.end()));
    pipedem::io::StateReader r(in, resume_ + " (the observer's part)");
    r(state...);
  }
  /// A checkpoint once the interval has passed (call from the run's observer).
  void observe(const Sim& s) {
    if (every_s_ > 0 && !closed_ && s.time_s() >= next_s_) {
      save(s);
      next_s_ += every_s_;
    }
  }
  /// No more checkpoints: call before the observation of the run's end that follows run_until(). A
  /// checkpoint holding that observation would make a run resumed from it observe the end twice.
  void close() { closed_ = true; }
  /// After run_until(): false if the run went to its end; true if a signal stopped it, after the
  /// checkpoint is written and the way to continue printed (the caller flushes its outputs and
  /// returns exit_code()).
  bool save_if_stopped(const Sim& s) const {
    if (!s.stopped()) return false;
    save(s);
    std::printf("\nstopped by signal %d at step %zu, t = %.6g s; wrote %s (continue with --resume %s)\n", pipedem::io::stop_signal(),
                s.soil.step_count(), s.time_s(), path_.c_str(), path_.c_str());
    return true;
  }
  static int exit_code() { return 128 + pipedem::io::stop_signal(); }

 private:
  void save(const Sim& s) const {
    std::ostringstream out;
    if (write_) {
      pipedem::io::StateWriter w(out);
      write_(w);
    }
    const std::string bytes = out.str();
    const std::vector<char> observer(bytes.begin(), bytes.end());
    s.save_checkpoint(path_, [&](pipedem::io::StateWriter& w) { w(observer); });
  }
  double every_s_, next_s_ = 0.0;
  bool closed_ = false;
  std::string path_, resume_;
  std::vector<char> observer_;  ///< a resumed run's observer state, as read, until track()
  std::function<void(pipedem::io::StateWriter&)> write_;
};

/// \brief A stop signal (SIGINT, SIGTERM) that arrived where there is no checkpoint to write: while
/// the packing is poured or grown (dem::settle and dem::expand_radii return early), or in the
/// triaxial test. Thrown by stop_if_signalled(), caught in main by stopped_exit(). Nothing is left
/// half-written: the packing file is written only once the packing is built (and then through a
/// temporary name), so the next run builds the packing afresh.
struct Stopped : std::runtime_error {
  Stopped(int signal, const char* phase) : std::runtime_error(phase), signal_number(signal) {}
  int signal_number;
};
/// Throws Stopped if a stop signal has arrived (call after each phase that looks at the flag).
inline void stop_if_signalled(const char* phase) {
  if (const int s = pipedem::io::stop_signal()) throw Stopped(s, phase);
}
/// What main does with a Stopped: say where it stopped, and return 128 + the signal's number.
inline int stopped_exit(const Stopped& s) {
  std::printf("\nstopped by signal %d %s: no checkpoint (this phase cannot be resumed; the next run starts it afresh)\n",
              s.signal_number, s.what());
  std::fflush(stdout);
  return 128 + s.signal_number;
}

/// Whether a run observed every `every` steps from its start has already observed a state at or
/// after time `t_s`: a switch its observer throws once (friction on, bonds made; the laws are the
/// code's, not the checkpoint's) is then to be thrown again in a resumed run before it goes on.
template <class Sim>
bool observed_since(const Sim& s, std::size_t every, double t_s) {
  const std::size_t last = s.soil.step_count() / every * every;
  return last > 0 && static_cast<double>(last) * s.soil.dt_s() >= t_s;
}

}  // namespace examples
