#pragma once
/// \file
/// \brief SIGINT and SIGTERM as a request to stop: once install_stop_handlers() has run, either
/// signal only sets a flag, and Simulator::run_until() returns at the end of the step it is in
/// (stopped() tells), and dem::settle() and dem::expand_radii() return early, so that the program
/// can write a checkpoint and its outputs and exit cleanly. A second signal while the first is still
/// pending takes the signal's default action (it ends the program at once), so that a program stuck
/// where nothing looks at the flag can still be stopped. Without the handlers the signals keep their
/// default action.
#include <csignal>

namespace pipedem::io {

namespace detail {
inline volatile std::sig_atomic_t stop_signal_received = 0;
inline void on_stop_signal(int signal_number) {
  if (stop_signal_received != 0) {  // asked twice: signal() and raise() are async-signal-safe
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
    return;
  }
  stop_signal_received = signal_number;
}
}  // namespace detail

/// Route SIGINT and SIGTERM to the stop flag.
inline void install_stop_handlers() {
  std::signal(SIGINT, detail::on_stop_signal);
  std::signal(SIGTERM, detail::on_stop_signal);
}
/// The signal that asked to stop (SIGINT, SIGTERM), or 0.
inline int stop_signal() { return detail::stop_signal_received; }
inline void clear_stop_signal() { detail::stop_signal_received = 0; }

}  // namespace pipedem::io
