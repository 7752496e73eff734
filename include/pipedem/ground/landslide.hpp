#pragma once
/// \file
/// \brief Lateral landslide: the ground inside the zone [x_lo, x_hi] moves across the pipe (+y)
/// by amount(t), the ground outside stays (paper 003: 100 mm over the central zone).
#include "pipedem/ground/movement.hpp"
#include "pipedem/walls/box.hpp"

namespace pipedem::ground {

struct Landslide {
  double zone_lo_x_m = 0.0, zone_hi_x_m = 0.0;
  Ramp movement;  ///< lateral movement of the zone [m], along +y

  void validate() const {
    if (!(zone_hi_x_m > zone_lo_x_m)) throw input_error("landslide.zone_hi_x_m - zone_lo_x_m", zone_hi_x_m - zone_lo_x_m, "> 0");
    movement.validate("landslide.movement");
  }
  bool inside(const Vec3& x) const { return x.x() >= zone_lo_x_m && x.x() <= zone_hi_x_m; }
  Vec3 displacement_m(const Vec3& x, double t_s) const { return {0.0, inside(x) ? movement.amount_m(t_s) : 0.0, 0.0}; }
  Vec3 velocity_mps(const Vec3& x, double t_s) const { return {0.0, inside(x) ? movement.rate_mps(t_s) : 0.0, 0.0}; }
  Vec3 pipe_end_displacement_m(const Vec3& end, double t_s) const { return displacement_m(end, t_s); }
  double duration_s() const { return movement.duration_s(); }

  /// \brief The box for a DEM slide: its side walls (y faces) cut at the zone's ends, the pieces
  /// inside moving along +y together and carrying the zone's grains with them, the rest still. The
  /// floor stays whole and unbounded, so that no gap opens under the zone as it moves and the grains
  /// that slump beside a moved piece or spill past a side wall's end still stand on it; the side
  /// pieces are thin faces (reach_behind_m = 0) that hold only what is in front of them, so a grain
  /// that slumps in behind a moved piece is not thrown back through it. Paper 003's numerical
  /// models displace the soil of the zone (its sec. 4); here the zone's side walls do.
  std::vector<ContainerPart> container(const Vec3& lo, const Vec3& hi, unsigned mask = 0b011111) const {
    validate();
    if (!(zone_lo_x_m > lo.x() && zone_hi_x_m < hi.x())) throw input_error("landslide zone", zone_lo_x_m, "inside the box's x range");
    const Vec3 v(0.0, movement.velocity_mps, 0.0);
    std::vector<ContainerPart> out;
    const auto w = walls::box(lo, hi, 0b111111);
    for (unsigned f = 0; f < 6; ++f) {
      if (!(mask & (1u << f))) continue;
      if (f == walls::y_low || f == walls::y_high) {
        const auto a = walls::split(w[f], 0, zone_lo_x_m);
        const auto b = walls::split(a[1], 0, zone_hi_x_m);
        for (auto piece : {ContainerPart{a[0], Vec3::Zero(), "side, outside the slide"}, ContainerPart{b[0], v, "side, sliding mass"},
                           ContainerPart{b[1], Vec3::Zero(), "side, outside the slide"}}) {
          piece.wall.reach_behind_m = 0.0;
          out.push_back(piece);
        }
      } else if (f == walls::z_low) {
        out.push_back({walls::Wall::plane(lo, Vec3::UnitZ()), Vec3::Zero(), "floor"});
      } else {
        out.push_back({w[f], Vec3::Zero(), f == walls::z_high ? "lid" : "end wall"});
      }
    }
    return out;
  }
};

}  // namespace pipedem::ground
