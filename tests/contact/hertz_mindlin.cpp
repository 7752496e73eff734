// Hertz-Mindlin against Chung and Ooi (2011), Granular Matter 13:643, test 1 (REFERENCES.md).
#include <doctest/doctest.h>

#include "../support/collision.hpp"

namespace hertz_test {
using namespace pipedem;

TEST_CASE("Hertz: Chung and Ooi test 1, duration, maximum overlap and peak force within 0.5 %") {
  struct Material {
    const char* name;
    double young, poisson, density, duration_s, overlap_m, force_n;
  };
  const Material cases[] = {{"glass", 4.8e10, 0.20, 2800, 40.34e-6, 274.1e-6, 10697},
                            {"limestone", 2.0e10, 0.25, 2500, 54.20e-6, 368.3e-6, 7108}};
  const double r = 0.01, v = 20.0;  // each sphere at 10 m/s toward the other
  for (const auto& mat : cases) {
    CAPTURE(mat.name);
    dem::Soil<contact::HertzMindlin, none, integrate::VelocityVerlet, search::BruteForce> soil;
    soil.law = {.young_modulus_pa = mat.young, .poisson_ratio = mat.poisson, .restitution = 1.0};
    const double m = mat.density * 4.0 / 3.0 * pi * r * r * r;
    const double e_star = mat.young / (2 * (1 - mat.poisson * mat.poisson)), r_star = r / 2;
    const auto res = test::collide(soil, r, m, v, mat.duration_s / 2000, 0.3, false, [&](double ov, double) {
      return 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(ov, 1.5);
    });
    CHECK(res.duration_s == doctest::Approx(mat.duration_s).epsilon(0.005));
    CHECK(res.max_overlap_m == doctest::Approx(mat.overlap_m).epsilon(0.005));
    CHECK(res.max_force_n == doctest::Approx(mat.force_n).epsilon(0.005));
    CHECK(res.energy_ratio == doctest::Approx(1.0).epsilon(1e-4));
  }
}

TEST_CASE("Hertz with damping: restitution close to the requested one") {
  // Tsuji's damping gives a restitution nearly independent of the speed and close to the input
  // (Antypov and Elliott 2011: within a few per cent for e >= 0.5).
  const double r = 0.01, m = 2500 * 4.0 / 3.0 * pi * r * r * r;
  for (double e : {0.9, 0.7, 0.5}) {
    CAPTURE(e);
    dem::Soil<contact::HertzMindlin, none, integrate::VelocityVerlet, search::BruteForce> soil;
    soil.law = {.young_modulus_pa = 1e8, .poisson_ratio = 0.3, .restitution = e};
    const auto res = test::collide(soil, r, m, 1.0, 2e-7, 0.5, false, [](double, double) { return 0.0; });
    CHECK(res.restitution == doctest::Approx(e).epsilon(0.05));
  }
}

}  // namespace hertz_test
