#pragma once
/// \file
/// \brief Settlement: the ground sinks by s(t) W(x) with a given profile W(x) >= 0 (positive
/// downward, so u_z = -s W) and s(t) rising linearly from 0 to 1 over time_to_full_s after start_s (paper 003: the
/// central 500 mm of the box, with the paper's Fourier fits of the measured base settlement).
#include <functional>

#include "pipedem/ground/movement.hpp"
#include "pipedem/walls/box.hpp"

namespace pipedem::ground {

/// \brief W(xi) = max(0, a0 + a1 cos(w xi) + b1 sin(w xi)) for |xi| <= half width, 0 outside,
/// xi = x - centre. Paper 003 fits with x in mm from mid-span; REFERENCES.md gives them in the form
/// used here (the printed constant term has lost its minus sign).
struct FourierProfile {
  double centre_x_m = 0.0;
  double half_width_m = 0.25;
  double a0_m = 0.0, a1_m = 0.0, b1_m = 0.0, w_per_m = 0.0;

  double operator()(double x) const {
    const double xi = x - centre_x_m;
    if (std::abs(xi) > half_width_m) return 0.0;
    return std::max(0.0, a0_m + a1_m * std::cos(w_per_m * xi) + b1_m * std::sin(w_per_m * xi));
  }
  /// Paper 003, 50 mm case: W = -45.83 + 95.08 cos(0.0043 x) - 0.14 sin(0.0043 x) [mm, x in mm]; W(0) = 49.25 mm.
  static FourierProfile paper003_50mm(double centre_x_m) { return {centre_x_m, 0.25, -45.83e-3, 95.08e-3, -0.14e-3, 4.3}; }
  /// Paper 003, 25 mm case: W = -40.78 + 65.65 cos(0.0036 x) - 0.16 sin(0.0036 x); W(0) = 24.87 mm.
  static FourierProfile paper003_25mm(double centre_x_m) { return {centre_x_m, 0.25, -40.78e-3, 65.65e-3, -0.16e-3, 3.6}; }
};

struct Settlement {
  std::function<double(double)> profile_m;  ///< W(x) [m], >= 0, finite
  double zone_lo_x_m = 0.0, zone_hi_x_m = 0.0;  ///< where W may be non-zero (for the container and the checks)
  double time_to_full_s = 1.0;  ///< time to reach the full profile [s]
  int floor_strips = 10;        ///< pieces of the DEM container's floor across the zone
  double start_s = 0.0;         ///< when the ground starts to sink [s] (a DEM soil settles first)

  void validate() const {
    if (!profile_m) throw input_error("settlement.profile_m", "empty", "a function W(x) [m]");
    if (!(zone_hi_x_m > zone_lo_x_m)) throw input_error("settlement.zone_hi_x_m - zone_lo_x_m", zone_hi_x_m - zone_lo_x_m, "> 0");
    check::positive("settlement.time_to_full_s", time_to_full_s);
    check::non_negative("settlement.start_s", start_s);
    // sample the profile across and beyond its zone
    const double span = zone_hi_x_m - zone_lo_x_m;
    for (int k = -100; k <= 200; ++k) {
      const double x = zone_lo_x_m + span * k / 100.0, w = profile_m(x);
      if (!std::isfinite(w)) throw input_error("settlement.profile_m(x) at x_m = " + std::to_string(x), w, "finite");
      if (w < 0.0) throw input_error("settlement.profile_m(x) at x_m = " + std::to_string(x), w, ">= 0 (positive downward)");
    }
  }
  double scale(double t_s) const { return std::clamp((t_s - start_s) / time_to_full_s, 0.0, 1.0); }
  bool sinking(double t_s) const { return t_s >= start_s && t_s < start_s + time_to_full_s; }
  Vec3 displacement_m(const Vec3& x, double t_s) const { return {0.0, 0.0, -scale(t_s) * profile_m(x.x())}; }
  Vec3 velocity_mps(const Vec3& x, double t_s) const {
    const double rate = sinking(t_s) ? 1.0 / time_to_full_s : 0.0;
    return {0.0, 0.0, -rate * profile_m(x.x())};
  }
  /// The deepest settlement so far [m] (W sampled at 201 points across the zone).
  double amount_m(double t_s) const {
    double w = 0.0;
    for (int k = 0; k <= 200; ++k) w = std::max(w, profile_m(zone_lo_x_m + (zone_hi_x_m - zone_lo_x_m) * k / 200.0));
    return scale(t_s) * w;
  }
  Vec3 pipe_end_displacement_m(const Vec3& end, double t_s) const { return displacement_m(end, t_s); }
  double duration_s() const { return start_s + time_to_full_s; }

  /// \brief The box with its floor cut into floor_strips pieces across the zone, each sinking at
  /// the rate of W at its centre (a trapdoor of steps that follows the profile); walls fixed. Same
  /// signature as every movement's, so that Simulator::set_ground's face mask arrives as the mask.
  std::vector<ContainerPart> container(const Vec3& lo, const Vec3& hi, unsigned mask = 0b011111) const {
    validate();
    const int strips = floor_strips;
    if (strips < 1) throw input_error("settlement.floor_strips", strips, ">= 1");
    if (!(zone_lo_x_m > lo.x() && zone_hi_x_m < hi.x()))
      throw input_error("settlement zone", zone_lo_x_m, "inside the box's x range");
    std::vector<ContainerPart> out;
    const auto w = walls::box(lo, hi, mask & ~(1u << walls::z_low));
    for (const auto& part : w) out.push_back({part, Vec3::Zero(), "wall"});
    if (!(mask & (1u << walls::z_low))) return out;
    walls::Wall rest = walls::box(lo, hi, 1u << walls::z_low).front();
    auto cut = walls::split(rest, 0, zone_lo_x_m);
    out.push_back({cut[0], Vec3::Zero(), "floor (outside the zone)"});
    rest = cut[1];
    const double width = (zone_hi_x_m - zone_lo_x_m) / strips;
    for (int k = 0; k < strips; ++k) {
      const double x1 = zone_lo_x_m + (k + 1) * width, xc = x1 - 0.5 * width;
      const Vec3 v(0.0, 0.0, -profile_m(xc) / time_to_full_s);
      if (k + 1 < strips) {
        cut = walls::split(rest, 0, x1);
        out.push_back({cut[0], v, "floor strip " + std::to_string(k)});
        rest = cut[1];
      } else {
        cut = walls::split(rest, 0, zone_hi_x_m);
        out.push_back({cut[0], v, "floor strip " + std::to_string(k)});
        out.push_back({cut[1], Vec3::Zero(), "floor (outside the zone)"});
      }
    }
    return out;
  }
};

}  // namespace pipedem::ground
