#pragma once
/// \file
/// \brief The annular pipe section: area, second and polar moments, and its fibres.
#include <cmath>
#include <vector>

#include "pipedem/core/errors.hpp"
#include "pipedem/core/types.hpp"

namespace pipedem::beam {

/// One fibre of a section: its centroid (y, z) in the section plane [m] and its area [m^2].
struct Fibre {
  double y_m, z_m, area_m2;
};

/// \brief A round pipe of outer diameter D_o and wall thickness t: A = pi (D_o^2 - D_i^2)/4,
/// I = pi (D_o^4 - D_i^4)/64, J = 2 I; fibres_around x fibres_through equal-angle, equal-thickness
/// sectors (16 x 4 by default). Fibre 0 of each ring is at the crown (+z); the angle runs toward +y.
struct AnnularSection {
  double outer_diameter_m = 0.0;
  double wall_thickness_m = 0.0;
  int fibres_around = 16;
  int fibres_through = 4;

  static AnnularSection from_diameters(double outer_m, double inner_m) {
    return {outer_m, 0.5 * (outer_m - inner_m)};
  }

  void validate() const {
    check::positive("section.outer_diameter_m", outer_diameter_m);
    if (!(wall_thickness_m > 0.0 && wall_thickness_m <= 0.5 * outer_diameter_m))
      throw input_error("section.wall_thickness_m", wall_thickness_m, "in (0, outer_diameter_m / 2]");
    if (fibres_around < 4) throw input_error("section.fibres_around", fibres_around, ">= 4");
    if (fibres_through < 1) throw input_error("section.fibres_through", fibres_through, ">= 1");
  }

  double inner_diameter_m() const { return outer_diameter_m - 2.0 * wall_thickness_m; }
  double area_m2() const {
    const double o = outer_diameter_m, i = inner_diameter_m();
    return pi * (o * o - i * i) / 4.0;
  }
  /// Second moment about either diameter [m^4].
  double second_moment_m4() const {
    const double o = outer_diameter_m, i = inner_diameter_m();
    return pi * (o * o * o * o - i * i * i * i) / 64.0;
  }
  /// Polar moment (torsion constant of a round tube) [m^4].
  double polar_moment_m4() const { return 2.0 * second_moment_m4(); }

  /// \brief The fibres: each a sector between radii r_k, r_k+1 and angles theta_m, theta_m+1, placed
  /// at the sector's centroid so that the fibre areas and first moments are exact.
  std::vector<Fibre> fibres() const {
    validate();
    std::vector<Fibre> out;
    const double ro = 0.5 * outer_diameter_m, ri = 0.5 * inner_diameter_m();
    const double dth = 2.0 * pi / fibres_around;
    for (int k = 0; k < fibres_through; ++k) {
      const double a = ri + (ro - ri) * k / fibres_through, b = ri + (ro - ri) * (k + 1) / fibres_through;
      const double area = 0.5 * dth * (b * b - a * a);
      // centroid radius of an annular sector: (2/3)(b^3 - a^3)/(b^2 - a^2) sin(dth/2)/(dth/2)
      const double rc = 2.0 / 3.0 * (b * b * b - a * a * a) / (b * b - a * a) * std::sin(0.5 * dth) / (0.5 * dth);
      for (int m = 0; m < fibres_around; ++m) {
        const double th = m * dth;
        out.push_back({rc * std::sin(th), rc * std::cos(th), area});
      }
    }
    return out;
  }
};

}  // namespace pipedem::beam
