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
  double grain_radius_m = 0.01; ///< the largest grain radius [m]: the container's margins (step faces, side walls)

  void validate() const {
    if (!profile_m) throw input_error("settlement.profile_m", "empty", "a function W(x) [m]");
    if (!(zone_hi_x_m > zone_lo_x_m)) throw input_error("settlement.zone_hi_x_m - zone_lo_x_m", zone_hi_x_m - zone_lo_x_m, "> 0");
    check::positive("settlement.time_to_full_s", time_to_full_s);
    check::non_negative("settlement.start_s", start_s);
    check::positive("settlement.grain_radius_m", grain_radius_m);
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
  /// Each step between two pieces is closed by a face hanging from the shallower piece (it moves
  /// with it, normal toward the deeper one, as deep as the step becomes and a grain radius more):
  /// without it a grain on the deeper piece that slid under the shallower one would find itself
  /// deep behind that piece's face and be thrown out. Its top edge stays half a grain radius below
  /// the floor, so that a grain on the corner touches the corner once, not twice. The side walls
  /// reach down as far as the floor sinks.
  std::vector<ContainerPart> container(const Vec3& lo, const Vec3& hi, unsigned mask = 0b011111) const {
    validate();
    const int strips = floor_strips;
    if (strips < 1) throw input_error("settlement.floor_strips", strips, ">= 1");
    if (!(zone_lo_x_m > lo.x() && zone_hi_x_m < hi.x()))
      throw input_error("settlement zone", zone_lo_x_m, "inside the box's x range");
    std::vector<ContainerPart> out;
    const double width = (zone_hi_x_m - zone_lo_x_m) / strips;
    double deepest = 0.0;
    for (int k = 0; k < strips; ++k) deepest = std::max(deepest, profile_m(zone_lo_x_m + (k + 0.5) * width));
    for (auto part : walls::box(lo, hi, mask & ~(1u << walls::z_low))) {
      if (std::abs(part.normal.y()) > 0.5) {  // a side wall: down as far as the floor sinks
        part.point_m.z() -= 0.5 * (deepest + grain_radius_m);
        (std::abs(part.u_axis.z()) > 0.5 ? part.half_u_m : part.half_v_m) += 0.5 * (deepest + grain_radius_m);
      }
      out.push_back({part, Vec3::Zero(), "wall"});
    }
    if (!(mask & (1u << walls::z_low))) return out;
    // the floor's pieces along x, each with its final depth
    struct Piece {
      walls::Wall wall;
      double depth_m;
      std::string name;
    };
    std::vector<Piece> pieces;
    walls::Wall rest = walls::box(lo, hi, 1u << walls::z_low).front();
    auto cut = walls::split(rest, 0, zone_lo_x_m);
    pieces.push_back({cut[0], 0.0, "floor (outside the zone)"});
    rest = cut[1];
    for (int k = 0; k < strips; ++k) {
      const double x1 = zone_lo_x_m + (k + 1) * width, xc = x1 - 0.5 * width;
      if (k + 1 < strips) {
        cut = walls::split(rest, 0, x1);
        pieces.push_back({cut[0], profile_m(xc), "floor strip " + std::to_string(k)});
        rest = cut[1];
      } else {
        cut = walls::split(rest, 0, zone_hi_x_m);
        pieces.push_back({cut[0], profile_m(xc), "floor strip " + std::to_string(k)});
        pieces.push_back({cut[1], 0.0, "floor (outside the zone)"});
      }
    }
    const auto velocity = [&](const Piece& p) { return Vec3(0.0, 0.0, -p.depth_m / time_to_full_s); };
    for (const auto& p : pieces) out.push_back({p.wall, velocity(p), p.name});
    const double half_y = 0.5 * (hi.y() - lo.y()), mid_y = 0.5 * (hi.y() + lo.y());
    for (std::size_t k = 0; k + 1 < pieces.size(); ++k) {
      const Piece &a = pieces[k], &b = pieces[k + 1];
      const double step = std::abs(b.depth_m - a.depth_m);
      if (step == 0.0) continue;
      const Piece& shallow = a.depth_m < b.depth_m ? a : b;
      const double x = a.wall.point_m.x() + a.wall.half_u_m * std::abs(a.wall.u_axis.x()) + a.wall.half_v_m * std::abs(a.wall.v_axis.x());
      const double top = lo.z() - 0.5 * grain_radius_m, depth = step + grain_radius_m;
      auto face = walls::Wall::rectangle(Vec3(x, mid_y, top - 0.5 * depth), Vec3(a.depth_m < b.depth_m ? 1.0 : -1.0, 0.0, 0.0),
                                         Vec3::UnitY(), half_y, 0.5 * depth);
      face.reach_behind_m = 0.0;  // it holds the grains over the deeper piece; those over the shallower one are behind it
      out.push_back({face, velocity(shallow), "step face at x " + std::to_string(x)});
    }
    return out;
  }
};

}  // namespace pipedem::ground
