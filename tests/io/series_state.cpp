// A run's series carried through a checkpoint: a CSV table and a VTK collection written in two
// parts, with the state saved between them, end as the files one uninterrupted writer gives.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <pipedem/dem/particle_set.hpp>
#include <pipedem/io/csv.hpp>
#include <pipedem/io/state_archive.hpp>
#include <pipedem/io/vtk.hpp>

namespace fs = std::filesystem;
using namespace pipedem;

namespace {
std::string file_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("pipedem_series_state_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
dem::ParticleSet two_spheres(double shift_m) {
  dem::ParticleSet p;
  p.add(Vec3(shift_m, 0, 0), 0.01, 2500);
  p.add(Vec3(0.05 + shift_m, 0, 0), 0.02, 2500);
  return p;
}
}  // namespace

TEST_CASE("series state: a table and frames written in two parts, through a checkpoint, are the uninterrupted files") {
  const std::vector<std::string> columns{"time_s", "value_m"};
  const auto rows = [](io::CsvTable& t, int from, int to) {
    for (int k = from; k < to; ++k) t.add({0.1 * k, 1.0 / (k + 3)});
  };
  const auto frames = [](io::VtkSeries& v, int from, int to) {
    for (int k = from; k < to; ++k) v.write(two_spheres(0.001 * k), 0.1 * k);
  };
  // the reference: one writer throughout
  const fs::path whole = fresh_dir("whole");
  {
    io::CsvTable t(whole / "series.csv", columns);
    io::VtkSeries v(whole, "soil");
    rows(t, 0, 7);
    frames(v, 0, 4);
    t.write();
  }
  // the first part, its state saved (as Checkpoints does), then a new writer that reads it back
  for (const std::string where : {"same", "new"}) {
    const fs::path first = fresh_dir("first_" + where);
    std::string saved;
    {
      io::CsvTable t(first / "series.csv", columns);
      io::VtkSeries v(first, "soil");
      rows(t, 0, 4);
      frames(v, 0, 2);
      std::ostringstream out;
      io::StateWriter w(out);
      w(t, v);
      saved = out.str();
    }
    const fs::path second = where == "same" ? first : fresh_dir("second_new");
    {
      io::CsvTable t(second / "series.csv", columns);
      io::VtkSeries v(second, "soil");
      std::istringstream in(saved);
      io::StateReader r(in, "saved");
      r(t, v);
      CHECK(t.rows() == 4);
      rows(t, 4, 7);
      frames(v, 2, 4);
    }  // the table writes its unwritten rows as it goes
    CHECK(file_text(second / "series.csv") == file_text(whole / "series.csv"));
    // the frames number on from the first part's in either directory
    for (const std::string f : {"soil_2.vtu", "soil_3.vtu"}) CHECK(file_text(second / f) == file_text(whole / f));
    if (where == "same") {
      CHECK(file_text(second / "soil.pvd") == file_text(whole / "soil.pvd"));
    } else {  // a new directory lists only the frames it holds
      const std::string pvd = file_text(second / "soil.pvd");
      CHECK(pvd.find("soil_0.vtu") == std::string::npos);
      CHECK(pvd.find("soil_2.vtu") != std::string::npos);
      CHECK(pvd.find("soil_3.vtu") != std::string::npos);
      CHECK(!fs::exists(second / "soil_0.vtu"));
    }
  }
}

TEST_CASE("state archive: lists of lists and of strings round-trip") {
  std::vector<std::vector<double>> table{{1.0, 2.5}, {}, {-3.0, 1e-300, 7.0}};
  std::vector<std::string> names{"a", "", "frame_12.vtu"};
  std::ostringstream out;
  io::StateWriter w(out);
  w(table, names);
  std::vector<std::vector<double>> table_back{{9.0}};
  std::vector<std::string> names_back;
  std::istringstream in(out.str());
  io::StateReader r(in, "saved");
  r(table_back, names_back);
  CHECK(table_back == table);
  CHECK(names_back == names);
}
