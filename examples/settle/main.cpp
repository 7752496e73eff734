// The settle scene of ../shared/peers/: a jittered lattice collapses under gravity into a dense
// packing in a box. The default demo until the paper examples land.
//
//   settle [--n 14] [--steps 12000] [--pts file] [--out out/settle] [--vtk-every 2000] [--csv-every 200]
//
// Prints a progress line, writes settle.csv (time series), VTK frames (settle.pvd) and settle.png.
// Expected at the default (5,488 spheres, 12,000 steps): about 4.1 contacts per particle, which is
// what LAMMPS reports for the same scene (4.13 in ../shared/peers/README.md).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "settle_scene.hpp"

int main(int argc, char** argv) {
  using namespace pipedem;
  int n = 14;
  std::size_t steps = 12000, vtk_every = 2000, csv_every = 200;
  std::string pts, out = "out/settle";
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string k = argv[a], v = argv[a + 1];
    if (k == "--n") n = std::stoi(v);
    else if (k == "--steps") steps = std::stoul(v);
    else if (k == "--pts") pts = v;
    else if (k == "--out") out = v;
    else if (k == "--vtk-every") vtk_every = std::stoul(v);
    else if (k == "--csv-every") csv_every = std::stoul(v);
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  try {
    check::in_range("--n", n, 1, 200, "1 to 200");
    settle::Soil soil;
    const double side = pts.empty() ? settle::make_lattice(soil, n) : settle::load_points(soil, pts);
    settle::configure(soil, side);
    std::printf("settle: %zu spheres r = %.3g m, box side %.4g m, kn 5e4 N/m, kt 1.5e4 N/m, gamma_n 3767 1/s, "
                "mu 0.5, dt %.3g s, %zu steps\n", soil.particles.size(), settle::radius_m, side, settle::time_step_s, steps);
    io::CsvTable csv(out + "/settle.csv", {"time_s", "kinetic_energy_j", "max_speed_mps", "contacts_per_particle", "top_m"});
    io::VtkSeries vtk(out, "settle");
    io::Progress progress(steps, soil.particles.size());
    auto sample = [&] {
      const double top = (soil.particles.position_m.row(2).transpose() + soil.particles.radius_m).maxCoeff();
      const double vmax = soil.particles.velocity_mps.colwise().norm().maxCoeff();
      csv.add({soil.time_s(), soil.particles.kinetic_energy_j(), vmax, settle::contacts_per_particle(soil), top});
    };
    soil.prepare();
    sample();
    vtk.write(soil.particles, 0.0);
    for (std::size_t k = 1; k <= steps; ++k) {
      soil.step();
      if (k % csv_every == 0 || k == steps) {
        sample();
        csv.write();
      }
      if (k % vtk_every == 0 || k == steps) vtk.write(soil.particles, soil.time_s());
      progress.update(k, soil.time_s(), "contacts/particle " + std::to_string(settle::contacts_per_particle(soil)), k == steps);
    }
    const double wall = progress.elapsed_s();
    const bool png = io::run_gnuplot(out + "/settle.gp",
        "set terminal pngcairo size 900,600\nset output 'settle.png'\nset datafile separator ','\n"
        "set multiplot layout 2,1 title 'settle scene: collapse of a lattice under gravity'\n"
        "set xlabel 'time [s]'\nset ylabel 'kinetic energy [J]'\nset logscale y\n"
        "plot 'settle.csv' using 1:2 with lines title 'kinetic energy'\nunset logscale y\n"
        "set key bottom right\nset ylabel 'contacts per particle'\nplot 'settle.csv' using 1:4 with lines title 'pipedem', "
        "4.13 with lines dashtype 2 title 'LAMMPS, same scene (peers README)'\nunset multiplot\n");
    std::printf("result: contacts/particle %.3f (LAMMPS on the peers' state: 4.13, relative %.1f %%), "
                "wall time %.1f s, %.3f us/particle-step, %zu rebuilds\n",
                settle::contacts_per_particle(soil), 100.0 * (settle::contacts_per_particle(soil) / 4.13 - 1.0), wall,
                wall / static_cast<double>(steps) / static_cast<double>(soil.particles.size()) * 1e6, soil.rebuild_count());
    std::printf("wrote %s/settle.csv, %s/settle.pvd (%zu frames)%s\n", out.c_str(), out.c_str(), vtk.frames(),
                png ? (", " + out + "/settle.png").c_str() : " (no gnuplot: settle.gp left for later)");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "settle: %s\n", e.what());
    return 1;
  }
  return 0;
}
