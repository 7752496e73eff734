// Element outputs against a cantilever's closed forms, with the signs of ARCHITECTURE.md.
#include <doctest/doctest.h>

#include <pipedem/beam.hpp>

namespace element_results_test {
using namespace pipedem;
using namespace pipedem::beam;

TEST_CASE("cantilever under a downward tip load: hogging M_y = -P (L - x), crown stretched by P (L - x) r / EI") {
  const double l = 3.0, p = 2000.0, axial = 5e4;
  const auto s = AnnularSection::from_diameters(0.1778, 0.1690);
  const LinearElastic steel{2.0e11, 0.3, 7850};
  auto m = Model::straight(Vec3::Zero(), Vec3(l, 0, 0), 6, s, steel);
  m.fix(0);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.dofs()));
  f[Model::dof(6, 2)] = -p;      // down
  f[Model::dof(6, 1)] = p;       // toward +y
  f[Model::dof(6, 0)] = axial;   // pulled
  const auto r = element_results(m, solve_static(m, f));
  const double ei = steel.young_modulus_pa * s.second_moment_m4(), ro = 0.5 * s.outer_diameter_m;
  for (std::size_t e = 0; e < r.size(); ++e) {
    const double x0 = l * static_cast<double>(e) / 6, x1 = l * static_cast<double>(e + 1) / 6;
    CHECK(r[e].axial_force_n == doctest::Approx(axial));
    CHECK(r[e].moment_y_nm[0] == doctest::Approx(-p * (l - x0)).epsilon(1e-9));
    CHECK(r[e].moment_y_nm[1] == doctest::Approx(-p * (l - x1)).epsilon(1e-9).scale(p * l));
    // bending toward +y: v = P x^2 (3L - x) / 6EI, v'' = P (L - x) / EI > 0, so M_z = +P (L - x): the +y
    // side is inside the bend (compressed), the -y springline stretched
    CHECK(r[e].moment_z_nm[0] == doctest::Approx(p * (l - x0)).epsilon(1e-9));
    const double eps0 = axial / (steel.young_modulus_pa * s.area_m2());
    CHECK(r[e].crown_strain[0] == doctest::Approx(eps0 + p * (l - x0) * ro / ei).epsilon(1e-9));
    CHECK(r[e].invert_strain[0] == doctest::Approx(eps0 - p * (l - x0) * ro / ei).epsilon(1e-9));
    CHECK(r[e].springline_plus_y_strain[0] == doctest::Approx(eps0 - p * (l - x0) * ro / ei).epsilon(1e-9));
    CHECK(r[e].springline_minus_y_strain[0] == doctest::Approx(eps0 + p * (l - x0) * ro / ei).epsilon(1e-9));
  }
}
}  // namespace element_results_test
