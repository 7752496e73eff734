#pragma once
/// \file
/// \brief Grain size distributions for packings: monodisperse, uniform in diameter, and discrete
/// fractions of a grading curve.
#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "pipedem/core/errors.hpp"

namespace pipedem::dem {

/// \brief A distribution of sphere diameters [m].
///
/// Discrete fractions are given by volume (mass), as a sieve grading is, and are drawn by number
/// with weights fraction / d^3, so that the drawn volume shares approach the given fractions.
class SizeDistribution {
 public:
  /// All spheres of diameter d [m].
  static SizeDistribution monodisperse(double diameter_m) { return uniform_diameter(diameter_m, diameter_m); }
  /// Diameter uniform between d_min and d_max [m] (paper 000: 2-6 cm).
  static SizeDistribution uniform_diameter(double d_min_m, double d_max_m) {
    check::positive("size_distribution.d_min_m", d_min_m);
    check::positive("size_distribution.d_max_m", d_max_m);
    if (d_max_m < d_min_m) throw input_error("size_distribution.d_max_m", d_max_m, ">= d_min_m = " + std::to_string(d_min_m));
    SizeDistribution s;
    s.lo_ = d_min_m;
    s.hi_ = d_max_m;
    return s;
  }
  /// Diameters d_k [m] with volume fractions f_k (normalised here; each >= 0, sum > 0).
  static SizeDistribution volume_fractions(const std::vector<double>& diameters_m, const std::vector<double>& fractions) {
    if (diameters_m.empty() || diameters_m.size() != fractions.size())
      throw input_error("size_distribution.fractions", static_cast<double>(fractions.size()),
                        "one fraction per diameter, at least one");
    SizeDistribution s;
    s.diameters_ = diameters_m;
    std::vector<double> w;
    for (std::size_t k = 0; k < diameters_m.size(); ++k) {
      check::positive("size_distribution.diameters_m", diameters_m[k]);
      check::non_negative("size_distribution.fractions", fractions[k]);
      w.push_back(fractions[k] / (diameters_m[k] * diameters_m[k] * diameters_m[k]));
    }
    double sum = 0;
    for (double x : w) sum += x;
    check::positive("size_distribution.fractions (sum)", sum);
    s.pick_ = std::discrete_distribution<std::size_t>(w.begin(), w.end());
    s.lo_ = *std::min_element(diameters_m.begin(), diameters_m.end());
    s.hi_ = *std::max_element(diameters_m.begin(), diameters_m.end());
    return s;
  }

  /// One diameter [m].
  template <class Rng>
  double draw(Rng& rng) {
    if (!diameters_.empty()) return diameters_[pick_(rng)];
    if (hi_ == lo_) return lo_;
    return std::uniform_real_distribution<double>(lo_, hi_)(rng);
  }
  /// Mean of d^3 [m^3] by number (for the count a solid volume needs).
  double mean_cube_m3() const {
    if (diameters_.empty()) return (hi_ == lo_) ? lo_ * lo_ * lo_ : (hi_ * hi_ * hi_ * hi_ - lo_ * lo_ * lo_ * lo_) / (4.0 * (hi_ - lo_));
    const auto p = pick_.probabilities();
    double m = 0;
    for (std::size_t k = 0; k < p.size(); ++k) m += p[k] * diameters_[k] * diameters_[k] * diameters_[k];
    return m;
  }
  double min_diameter_m() const { return lo_; }
  double max_diameter_m() const { return hi_; }

 private:
  double lo_ = 0, hi_ = 0;
  std::vector<double> diameters_;
  std::discrete_distribution<std::size_t> pick_;
};

}  // namespace pipedem::dem
