#pragma once
/// \file
/// \brief What a packing is: porosity in a box (sphere volumes clipped exactly by the box),
/// coordination number, and the height of the free surface.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "pipedem/core/errors.hpp"
#include "pipedem/core/types.hpp"
#include "pipedem/dem/particle_set.hpp"

namespace pipedem::dem {

namespace detail {
/// Area of the disc of radius rho about the origin with x >= a and y >= b.
inline double disc_corner_area(double rho, double a, double b) {
  if (rho <= 0.0 || a >= rho || b >= rho) return 0.0;
  // primitive of sqrt(rho^2 - x^2)
  auto P = [rho](double x) {
    x = std::clamp(x, -rho, rho);
    return 0.5 * (x * std::sqrt(std::max(0.0, rho * rho - x * x)) + rho * rho * std::asin(x / rho));
  };
  auto chord = [&](double x0, double x1) { return x1 > x0 ? 2.0 * (P(x1) - P(x0)) : 0.0; };     // integral of 2 s
  auto upper = [&](double x0, double x1) { return x1 > x0 ? P(x1) - P(x0) - b * (x1 - x0) : 0.0; };  // integral of s - b
  const double x0 = std::max(a, -rho);
  if (b <= -rho) return chord(x0, rho);
  const double c = std::sqrt(rho * rho - b * b);  // where s(x) = |b|
  if (b >= 0.0) return upper(std::max(x0, -c), c);
  // b < 0: s - b inside |x| < c, the whole chord 2 s outside
  return chord(x0, std::min(-c, rho)) + upper(std::max(x0, -c), c) + chord(std::max(x0, c), rho);
}
/// Area of the disc of radius rho about (cx, cy) inside [x0, x1] x [y0, y1].
inline double disc_rectangle_area(double rho, double cx, double cy, double x0, double x1, double y0, double y1) {
  x0 -= cx, x1 -= cx, y0 -= cy, y1 -= cy;
  return disc_corner_area(rho, x0, y0) - disc_corner_area(rho, x1, y0) - disc_corner_area(rho, x0, y1) + disc_corner_area(rho, x1, y1);
}
}  // namespace detail

/// \brief Volume of the sphere (centre c, radius r) inside the box [lo, hi] [m^3]: the exact disc
/// areas of its slices, integrated along z by Gauss-Legendre in z = r sin(theta), piecewise between
/// the kinks (relative error below 1e-8; exact for a sphere wholly inside).
inline double sphere_in_box_volume_m3(const Vec3& c, double r, const Vec3& lo, const Vec3& hi) {
  if (((c.array() - r) >= lo.array()).all() && ((c.array() + r) <= hi.array()).all()) return 4.0 / 3.0 * pi * r * r * r;
  for (int k = 0; k < 3; ++k)
    if (c[k] + r <= lo[k] || c[k] - r >= hi[k]) return 0.0;
  const double t0 = std::asin(std::clamp((lo.z() - c.z()) / r, -1.0, 1.0)), t1 = std::asin(std::clamp((hi.z() - c.z()) / r, -1.0, 1.0));
  // Gauss-Legendre nodes and weights on [-1, 1], 24 points from the Newton iteration on P_24
  static const auto rule = [] {
    constexpr int n = 24;
    std::array<std::array<double, 2>, n> w{};
    for (int i = 0; i < n; ++i) {
      double x = std::cos(pi * (i + 0.75) / (n + 0.5)), dp = 1.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = x;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (x * p1 - p0) / (x * x - 1.0);
        const double dx = p1 / dp;
        x -= dx;
        if (std::abs(dx) < 1e-16) break;
      }
      w[static_cast<std::size_t>(i)] = {x, 2.0 / ((1.0 - x * x) * dp * dp)};
    }
    return w;
  }();
  // A(rho) has kinks where the slice's disc starts to cross a face or a corner of the rectangle:
  // integrate piecewise between them so that each piece is smooth
  std::vector<double> cuts{t0, t1};
  const double dx0 = c.x() - lo.x(), dx1 = hi.x() - c.x(), dy0 = c.y() - lo.y(), dy1 = hi.y() - c.y();
  for (double d : {dx0, dx1, dy0, dy1, std::hypot(dx0, dy0), std::hypot(dx0, dy1), std::hypot(dx1, dy0), std::hypot(dx1, dy1)})
    if (std::abs(d) < r)
      for (double t : {std::acos(std::abs(d) / r), -std::acos(std::abs(d) / r)})
        if (t > t0 && t < t1) cuts.push_back(t);
  std::sort(cuts.begin(), cuts.end());
  double v = 0.0;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double mid = 0.5 * (cuts[k] + cuts[k + 1]), half = 0.5 * (cuts[k + 1] - cuts[k]);
    for (const auto& [x, w] : rule) {
      const double t = mid + half * x, rho = r * std::cos(t);
      v += half * w * detail::disc_rectangle_area(rho, c.x(), c.y(), lo.x(), hi.x(), lo.y(), hi.y()) * r * std::cos(t);
    }
  }
  return v;
}

/// \brief Porosity of the box [lo, hi]: one minus the sphere volume inside it over its volume
/// (overlaps of touching spheres, a small fraction of a per cent, count twice).
inline double porosity(const ParticleSet& p, const Vec3& lo, const Vec3& hi) {
  for (int k = 0; k < 3; ++k)
    if (!(hi[k] > lo[k])) throw input_error("porosity box hi_m", hi[k], "> lo_m in every axis");
  double solid = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    solid += sphere_in_box_volume_m3(p.position_m.col(k), p.radius_m[k], lo, hi);
  }
  return 1.0 - solid / (hi - lo).prod();
}

/// \brief Mean particle-particle contacts per particle, 2 P / N (wall contacts not counted).
template <class SoilT>
double coordination_number(const SoilT& soil) {
  const auto n = soil.particles.size();
  return n ? 2.0 * static_cast<double>(soil.touching_pairs()) / static_cast<double>(n) : 0.0;
}

/// \brief Height of the free surface over the footprint [x0, x1] x [y0, y1]: the given quantile
/// of the particles' tops (0.98 keeps a stray grain from counting) [m].
inline double surface_height_m(const ParticleSet& p, double x0, double x1, double y0, double y1, double quantile = 0.98) {
  std::vector<double> tops;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const Vec3 x = p.position_m.col(k);
    if (x.x() >= x0 && x.x() <= x1 && x.y() >= y0 && x.y() <= y1) tops.push_back(x.z() + p.radius_m[k]);
  }
  if (tops.empty()) throw input_error("surface footprint", x1 - x0, "a footprint holding particles");
  std::sort(tops.begin(), tops.end());
  return tops[std::min(tops.size() - 1, static_cast<std::size_t>(quantile * static_cast<double>(tops.size())))];
}

}  // namespace pipedem::dem
