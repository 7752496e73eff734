// A sphere dropped on a floor settles at rest: the consumer checks it got a working library.
#include <pipedem/pipedem.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace pipedem;
  dem::Soil<contact::LinearSpringDashpot> soil;
  soil.law = {.normal_stiffness_npm = 1e4, .tangential_stiffness_npm = 0, .normal_damping_nspm = 2.0,
              .friction_coefficient = 0.5};
  soil.particles.add(Vec3(0, 0, 0.011), 0.01, 2500.0);
  soil.walls.push_back(walls::Wall::plane(Vec3::Zero(), Vec3::UnitZ()));
  soil.time_step.time_step_s = 1e-5;
  soil.run(20000);
  const double m = soil.particles.mass_kg[0];
  const double expected = 0.01 - m * 9.81 / 1e4;  // resting overlap mg / kn
  const double z = soil.particles.position_m(2, 0);
  std::printf("z = %.9f m, expected %.9f m\n", z, expected);
  return std::abs(z - expected) < 1e-6 ? 0 : 1;
}
