#pragma once
/// \file
/// \brief SIGINT and SIGTERM as a request to stop: once install_stop_handlers() has run, either
/// signal only sets a flag, and Simulator::run_until() returns at the end of the step it is in
/// (stopped() tells), so that the program can write a checkpoint and its outputs and exit cleanly.
/// Without the handlers the signals keep their default action.
#include <csignal>

namespace pipedem::io {

namespace detail {
inline volatile std::sig_atomic_t stop_signal_received = 0;
inline void on_stop_signal(int signal_number) { stop_signal_received = signal_number; }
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
