// Stop signals, in child processes (a handler installed here would stay for every later test): the
// first SIGINT or SIGTERM only sets the flag; a second one while it is pending takes the default
// action and ends the process, as POSIX defines it (killed by that signal).
#include <doctest/doctest.h>

#include <csignal>
#include <sys/wait.h>
#include <unistd.h>

#include <pipedem/io/stop_signal.hpp>

namespace stop_signal_test {

/// Runs `child` in a forked process and returns its wait status.
template <class F>
int in_child(F child) {
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) _exit(child());
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  return status;
}

TEST_CASE("a stop signal sets the flag and the process goes on; a second one ends it") {
  for (const int sig : {SIGINT, SIGTERM}) {
    const int once = in_child([sig] {
      pipedem::io::install_stop_handlers();
      if (pipedem::io::stop_signal() != 0) return 3;
      std::raise(sig);
      return pipedem::io::stop_signal() == sig ? 0 : 4;
    });
    CHECK(WIFEXITED(once));
    CHECK(WEXITSTATUS(once) == 0);
    const int twice = in_child([sig] {
      pipedem::io::install_stop_handlers();
      std::raise(sig);
      std::raise(sig);
      return 5;  // still alive: the second signal was swallowed
    });
    CHECK(WIFSIGNALED(twice));
    CHECK(WTERMSIG(twice) == sig);
  }
}

}  // namespace stop_signal_test
