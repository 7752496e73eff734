// Bilinear steel fibre by fibre: the fully plastic moment of an annulus (REFERENCES.md), elastic
// unloading, separate tension and compression yield.
#include <doctest/doctest.h>

#include <pipedem/beam.hpp>

namespace fibre_test {
using namespace pipedem;
using namespace pipedem::beam;

const BilinearSteel perfectly_plastic{2.0e11, 0.0, 2.41e8, -2.41e8, 7850};

double plastic_moment_ratio(int around, int through) {
  AnnularSection s = AnnularSection::from_diameters(0.1778, 0.1690);
  s.fibres_around = around;
  s.fibres_through = through;
  FibreSection<BilinearSteel> fs(s, perfectly_plastic);
  const double ky = 2.41e8 / 2.0e11 / (0.5 * 0.1778);  // first yield at the surface
  SectionForces f;
  for (int k = 1; k <= 400; ++k) {  // curvature grown to 40x first yield, committed step by step
    f = fs.respond({0.0, 0.1 * k * ky, 0.0});
    fs.commit();
  }
  const double o = 0.1778, i = 0.1690;
  return f.moment_y_nm / (2.41e8 * (o * o * o - i * i * i) / 6.0);
}

TEST_CASE("zero hardening: the moment approaches sigma_y (Do^3 - Di^3)/6, within 2 % at 16 x 4 fibres") {
  const double r16 = plastic_moment_ratio(16, 4);
  CHECK(r16 == doctest::Approx(1.0).epsilon(0.02));
  // and converges as fibres are added
  const double r64 = plastic_moment_ratio(64, 8);
  CHECK(std::abs(r64 - 1.0) < std::abs(r16 - 1.0));
  CHECK(r64 == doctest::Approx(1.0).epsilon(0.002));
}

TEST_CASE("unloading from a plastic state follows the elastic slope") {
  const AnnularSection s = AnnularSection::from_diameters(0.1778, 0.1690);
  FibreSection<BilinearSteel> fs(s, BilinearSteel{});
  const double ky = 2.41e8 / 2.0e11 / (0.5 * 0.1778);
  for (int k = 1; k <= 50; ++k) {
    fs.respond({0.0, 0.1 * k * ky, 0.0});
    fs.commit();
  }
  CHECK(fs.max_equivalent_plastic_strain() > 0.0);
  const double m_top = fs.respond({0.0, 5.0 * ky, 0.0}).moment_y_nm;
  const double m_back = fs.respond({0.0, 4.9 * ky, 0.0}).moment_y_nm;
  double ei = 0;  // the fibre section's elastic EI: sum of E A z^2
  for (const auto& f : s.fibres()) ei += 2.0e11 * f.area_m2 * f.z_m * f.z_m;
  CHECK((m_top - m_back) / (0.1 * ky) == doctest::Approx(ei).epsilon(1e-9));
}

TEST_CASE("separate tension and compression yield; hardening at E_t; the section's surface strains") {
  const AnnularSection s = AnnularSection::from_diameters(0.1778, 0.1690);
  const BilinearSteel steel{2.0e11, 1.4e9, 3.0e8, -2.0e8, 7850};
  const double a = s.area_m2();
  FibreSection<BilinearSteel> pull(s, steel), push(s, steel);
  CHECK(pull.respond({0.002, 0, 0}).axial_n == doctest::Approx(a * (3.0e8 + 1.4e9 * (0.002 - 3.0e8 / 2.0e11))));
  CHECK(push.respond({-0.002, 0, 0}).axial_n == doctest::Approx(-a * (2.0e8 + 1.4e9 * (0.002 - 2.0e8 / 2.0e11))));
  CHECK(pull.respond({0.001, 0, 0}).axial_n == doctest::Approx(a * 2.0e11 * 0.001));  // elastic below yield
  const auto e = pull.surface_strains({1e-4, 0.01, -0.02});
  CHECK(e.crown == doctest::Approx(1e-4 - 0.0889 * 0.01));   // M_y > 0 compresses the crown
  CHECK(e.invert == doctest::Approx(1e-4 + 0.0889 * 0.01));
  CHECK(e.springline_minus_y == doctest::Approx(1e-4 - 0.0889 * 0.02));
}

TEST_CASE("bilinear steel: a yield stress of the wrong sign is refused") {
  CHECK_THROWS_WITH_AS((BilinearSteel{2e11, 1.4e9, 2.41e8, 2.41e8, 7850}.validate()),
                       "bilinear_steel.yield_compression_pa = 2.41e+08 is invalid; allowed: < 0 (compression is negative)",
                       input_error);
  CHECK_THROWS_AS((BilinearSteel{2e11, 1.4e9, -1.0, -2.41e8, 7850}.validate()), input_error);
  CHECK_THROWS_AS((BilinearSteel{2e11, 3e11, 2.41e8, -2.41e8, 7850}.validate()), input_error);
}
}  // namespace fibre_test
