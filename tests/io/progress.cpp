// The progress line, in a child process whose standard output and error go to one file, as in
// `example > log 2>&1`: what the program printed before a progress line comes before it in the log.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include <pipedem/io/progress.hpp>

TEST_CASE("a log of both streams has the program's lines and the progress line in the order printed") {
  char path[] = "/tmp/pipedem_progress_XXXXXX";
  const int fd = mkstemp(path);
  REQUIRE(fd >= 0);
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    if (!std::freopen(path, "w", stdout)) _exit(3);
    dup2(fileno(stdout), STDERR_FILENO);              // one open file, one offset, as `> log 2>&1` makes it
    std::setvbuf(stdout, nullptr, _IOFBF, 1 << 16);  // a file's buffering (set before the stream's first use)
    std::printf("packing: 100 grains\n");
    pipedem::io::Progress progress(10, 100);
    progress.update(5, 0.5, "ground 0 m", true);
    std::printf("key numbers\n");
    std::fflush(stdout);
    _exit(0);
  }
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  close(fd);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(path);
  const std::string log = text.str();
  const auto before = log.find("packing: 100 grains"), line = log.find("step 5/10"), after = log.find("key numbers");
  REQUIRE(before != std::string::npos);
  REQUIRE(line != std::string::npos);
  REQUIRE(after != std::string::npos);
  CHECK(before < line);
  CHECK(line < after);
}
