#pragma once
// Runs that lose nothing, as every coupled example offers them: `--checkpoint-every S` writes
// <out>/checkpoint.bin every S seconds of simulated time (replacing it), SIGINT or SIGTERM ends the
// run at the end of a step with that checkpoint and the outputs so far written (exit code 128 + the
// signal's number), and `--resume FILE` continues from such a checkpoint, the scene built from the
// same options and packing (the state comes from the file). The checkpoint also holds what the
// program's observer keeps (its series so far, its peaks, its frames' list: track()), so a resumed
// run writes the outputs an uninterrupted one writes, whichever --out it is given.
// The examples that build their packing (strike_slip, reverse_fault, geohazards on the soil alone,
// axial_pullout around the pipe held still) also checkpoint that build, to <out>/pour_checkpoint.bin
// (PourCheckpoints): `--resume` with that file goes on with it where it stopped and then runs the
// scene as a fresh run would.
#include <cstdio>
#include <filesystem>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <pipedem/pipedem.hpp>

#include "cli.hpp"

namespace examples {

/// The first line of a pour's checkpoint (PourCheckpoints); a pour in more than one body (a
/// simulator, then another) adds the phase's name to it.
inline constexpr const char* pour_checkpoint_kind = "pipedem-pour-checkpoint 1";

struct CheckpointOptions {
  double every_s = 0.0;  ///< simulated time between checkpoints [s]; 0: none but the one a stop signal writes
  std::string resume;    ///< a checkpoint to continue from; empty: start afresh
  bool pour = false;     ///< `resume` is a pour's checkpoint (PourCheckpoints), not a coupled run's (told once: the pour removes it)

  /// Whether `resume` is a pour's checkpoint.
  bool resumes_pour() const { return pour; }
  /// A pour's checkpoint continues a pour: refused with a packing given, as no pour then runs.
  void check_packing(const std::string& packing) const {
    if (resumes_pour() && !packing.empty())
      throw pipedem::input_error("--resume", resume, "a coupled run's checkpoint when --packing is given (this one is of the pour, which --packing skips)");
  }

  /// Reads --checkpoint-every or --resume if `args` is at one; false for any other option.
  bool read(Arguments& args) {
    if (args.is("--checkpoint-every")) {
      every_s = args.number();
      pipedem::check::non_negative("--checkpoint-every", every_s);
    } else if (args.is("--resume")) {
      resume = args.value();
      pour = pipedem::io::checkpoint_kind(resume).rfind(pour_checkpoint_kind, 0) == 0;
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
  Checkpoints(Sim& sim, const CheckpointOptions& o, std::string path)
      : every_s_(o.every_s), path_(std::move(path)), resume_(o.resumes_pour() ? std::string() : o.resume) {  // a pour's is the pour's to read
    if (!resume_.empty()) {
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

/// \brief A stop signal (SIGINT, SIGTERM) before the coupled run: while the packing is built
/// (thrown by PourCheckpoints::save_if_stopped, after it wrote the pour's checkpoint), or in the
/// triaxial test (after it wrote its checkpoint). Caught in main by stopped_exit(). Nothing is left
/// half-written: the packing file is written only once the packing is built (and then through a
/// temporary name).
struct Stopped : std::runtime_error {
  Stopped(int signal, const char* phase, std::string checkpoint_path)
      : std::runtime_error(phase), signal_number(signal), checkpoint(std::move(checkpoint_path)) {}
  int signal_number;
  std::string checkpoint;  ///< the checkpoint written
};
/// What main does with a Stopped: say where it stopped and how to go on, and return 128 + the signal's number.
inline int stopped_exit(const Stopped& s) {
  std::printf("\nstopped by signal %d %s; wrote %s (continue with --resume %s)\n", s.signal_number, s.what(), s.checkpoint.c_str(),
              s.checkpoint.c_str());
  std::fflush(stdout);
  return 128 + s.signal_number;
}

/// Where a program writing into `out` keeps its pour's checkpoint.
inline std::string pour_checkpoint_path(const std::string& out) { return out + "/pour_checkpoint.bin"; }
/// \brief A pour's checkpoints: `body` (a soil on its own, or a simulator holding the pipe still)
/// and `State` (where the pour stands: a settle's report, say) written to `path` every
/// --checkpoint-every seconds of simulated time (call observe() where the state is whole: at a
/// settle's checks, after a growth stage) and when a stop signal ends the pour (save_if_stopped).
/// With --resume at such a file of this `kind`, the body's state and `State` are read back into the
/// body the program has built afresh (its cloud included), and the pour goes on from from() as if it
/// had never stopped. done() removes the file once the packing it leads to is built.
template <class Body, class State = pipedem::dem::SettleReport>
class PourCheckpoints {
 public:
  PourCheckpoints(Body& body, const CheckpointOptions& o, std::string path, std::string kind = pour_checkpoint_kind)
      : body_(body), every_s_(o.every_s), path_(std::move(path)), kind_(std::move(kind)) {
    if (o.resumes_pour() && pipedem::io::checkpoint_kind(o.resume) == kind_) {
      if constexpr (is_simulator)
        body.load_checkpoint(o.resume, [&](pipedem::io::StateReader& r) { r(from_); }, kind_);
      else
        pipedem::dem::load_checkpoint(body, o.resume, [&](pipedem::io::StateReader& r) { r(from_); }, kind_);
      resumed_ = true;
      std::printf("resumed the pour from %s at t = %.6g s\n", o.resume.c_str(), body.time_s());
    }
    next_s_ = body.time_s() + every_s_;
  }
  /// Whether this body's state came from the checkpoint given to --resume.
  bool resumed() const { return resumed_; }
  /// Where the pour stands (as a fresh State for a fresh pour).
  const State& from() const { return from_; }
  /// Where the pour's state is whole: a checkpoint once the interval has passed.
  void observe(const State& s) {
    if (every_s_ > 0 && body_.time_s() >= next_s_) {
      save(s);
      next_s_ += every_s_;
    }
  }
  /// If a stop signal ended the pour's present phase (`stopped`), writes the checkpoint and throws
  /// Stopped (main's stopped_exit says how to go on).
  void save_if_stopped(const State& s, bool stopped, const char* phase) const {
    if (!stopped) return;
    save(s);
    throw Stopped(pipedem::io::stop_signal(), phase, path_);
  }
  /// The same, for a state that says itself whether a signal stopped it (a settle's report).
  void save_if_stopped(const State& s, const char* phase) const
    requires requires { bool(s.stopped); }
  {
    save_if_stopped(s, s.stopped, phase);
  }
  /// The packing is built (and saved): its file takes the place of the checkpoints.
  void done() const { std::filesystem::remove(path_); }

 private:
  static constexpr bool is_simulator = requires(Body& b) { b.soil; };
  void save(const State& s) const {
    auto write = [&](pipedem::io::StateWriter& w) { w(s); };
    if constexpr (is_simulator)
      body_.save_checkpoint(path_, write, kind_);
    else
      pipedem::dem::save_checkpoint(body_, path_, write, kind_);
  }
  Body& body_;
  double every_s_, next_s_ = 0.0;
  std::string path_, kind_;
  State from_{};
  bool resumed_ = false;
};

/// Whether a run observed every `every` steps from its start has already observed a state at or
/// after time `t_s`: a switch its observer throws once (friction on, bonds made; the laws are the
/// code's, not the checkpoint's) is then to be thrown again in a resumed run before it goes on.
template <class Sim>
bool observed_since(const Sim& s, std::size_t every, double t_s) {
  const std::size_t last = s.soil.step_count() / every * every;
  return last > 0 && static_cast<double>(last) * s.soil.dt_s() >= t_s;
}

}  // namespace examples
