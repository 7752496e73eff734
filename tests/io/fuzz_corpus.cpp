// Regression test for the AFL++ runs (scripts/fuzz.sh): every input in the kept corpus and every
// input that once crashed a reader is read again, and each either parses or raises input_error.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <pipedem/coupling/pipe_start.hpp>
#include <pipedem/dem/packing/packing_file.hpp>
#include <pipedem/io/parameter_file.hpp>

namespace fs = std::filesystem;

namespace {
/// Reads every file under `dir` whose name starts with `prefix` through `read`; returns how many
/// parsed and how many were refused with input_error (anything else fails the test).
template <class Read>
std::pair<int, int> replay(const fs::path& dir, const std::string& prefix, Read read) {
  int parsed = 0, refused = 0;
  if (!fs::exists(dir)) return {0, 0};
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file() || name.rfind(prefix, 0) != 0 || name == "README") continue;
    std::ifstream f(entry.path(), std::ios::binary);
    std::stringstream in;
    in << f.rdbuf();
    CAPTURE(entry.path().string());
    try {
      read(in);
      ++parsed;
    } catch (const pipedem::input_error&) {
      ++refused;
    } catch (const std::exception& e) {
      FAIL("not an input_error: " << e.what());
    }
  }
  return {parsed, refused};
}
const fs::path fuzz_dir = PIPEDEM_FUZZ_DIR;
}  // namespace

TEST_CASE("fuzz corpus: packing files parse or raise input_error") {
  const auto [parsed, refused] = replay(fuzz_dir / "corpus" / "packing", "", [](std::istream& in) { (void)pipedem::dem::parse_packing(in); });
  MESSAGE("packing corpus: " << parsed << " parsed, " << refused << " refused");
  CHECK(parsed >= 3);  // the seeds two_spheres, empty and tiny are valid
  CHECK(refused >= 1);  // the seed truncated is not
  replay(fuzz_dir / "crashes", "packing-", [](std::istream& in) { (void)pipedem::dem::parse_packing(in); });
}

TEST_CASE("fuzz corpus: pipe starts parse or raise input_error") {
  const auto read = [](std::istream& in) { (void)pipedem::coupling::parse_pipe_start(in, "corpus", 3, 10); };  // as the harness reads them
  const auto [parsed, refused] = replay(fuzz_dir / "corpus" / "pipe_start", "", read);
  MESSAGE("pipe start corpus: " << parsed << " parsed, " << refused << " refused");
  CHECK(parsed >= 3);   // the seeds shape_v1, contacts_v2 and no_contacts are valid
  CHECK(refused >= 1);  // the seed truncated is not
  replay(fuzz_dir / "crashes", "pipe_start-", read);
}

TEST_CASE("fuzz corpus: parameter files parse or raise input_error") {
  auto read = [](std::istream& in) {
    for (const auto& p : pipedem::io::parse_parameters(in)) {
      try {
        (void)pipedem::io::parse_number(p.name, p.value);
      } catch (const pipedem::input_error&) {
      }
    }
  };
  const auto [parsed, refused] = replay(fuzz_dir / "corpus" / "parameters", "", read);
  MESSAGE("parameter corpus: " << parsed << " parsed, " << refused << " refused");
  CHECK(parsed >= 3);
  replay(fuzz_dir / "crashes", "parameters-", read);
}
