#pragma once
/// \file
/// \brief Dip-slip faults: a plane striking along y through (x_f, z_f), dipping at delta from
/// horizontal down toward +x. The block above it (the +x side at the pipe's depth) is the hanging
/// wall. Reverse: it moves up the dip, along (-cos delta, 0, sin delta); normal: down the dip,
/// along (cos delta, 0, -sin delta). Vertical dislocation is delta = 90 deg moving up (+z)
/// (ARCHITECTURE.md, Conventions; paper 000: 61 and 45 deg at 1 m/s; paper 002: 45 deg at 0.5 m/s).
#include "pipedem/ground/strike_slip.hpp"

namespace pipedem::ground {

enum class Sense { reverse, normal };

struct DipSlip {
  double fault_x_m = 0.0;   ///< where the plane crosses the pipe axis
  double fault_z_m = 0.0;   ///< the depth (z) of that crossing: the pipe axis
  double dip_deg = 45.0;    ///< delta in (0, 90]
  Sense sense = Sense::reverse;
  Ramp offset;              ///< slip along the dip of the hanging wall relative to the foot wall
  MovingBlock moving = MovingBlock::plus_x;

  void validate() const {
    check::finite("dip_slip.fault_x_m", fault_x_m);
    check::finite("dip_slip.fault_z_m", fault_z_m);
    if (!(dip_deg > 0.0 && dip_deg <= 90.0)) throw input_error("dip_slip.dip_deg", dip_deg, "(0, 90] deg");
    offset.validate("dip_slip.offset");
  }
  /// Motion of the hanging wall relative to the foot wall, unit.
  Vec3 slip_direction() const {
    const double d = dip_deg * pi / 180.0;
    const Vec3 up_dip(-std::cos(d), 0.0, std::sin(d));
    return sense == Sense::reverse ? up_dip : Vec3(-up_dip);
  }
  /// > 0 in the hanging wall (right of the plane at the point's depth).
  double side_m(const Vec3& x) const {
    const double d = dip_deg * pi / 180.0;
    return (x.x() - fault_x_m) * std::sin(d) + (x.z() - fault_z_m) * std::cos(d);
  }
  /// x of the plane at height z.
  double trace_x_m(double z) const { return fault_x_m + (fault_z_m - z) / std::tan(dip_deg * pi / 180.0); }

  Vec3 displacement_m(const Vec3& x, double t_s) const {
    const auto s = shares(moving);
    return share(side_m(x), s) * offset.amount_m(t_s) * slip_direction();
  }
  Vec3 velocity_mps(const Vec3& x, double t_s) const {
    const auto s = shares(moving);
    return share(side_m(x), s) * offset.rate_mps(t_s) * slip_direction();
  }
  Vec3 pipe_end_displacement_m(const Vec3& end, double t_s) const { return displacement_m(end, t_s); }
  double duration_s() const { return offset.duration_s(); }

  /// \brief The box [lo, hi] cut by the fault: the floor at the plane's trace on the floor, each
  /// end wall with its block, the fault face below the floor that the offset exposes, and the side
  /// walls whole and still, as a sandbox's glass walls (pieces cut along the inclined plane would
  /// open gaps as the block moves, and the grains leave through them). Floor pieces and the face
  /// hold only what is in front of them (`reach_behind_m = 0`): the rising hanging-wall floor
  /// passes over grains of the foot wall that are beside the plane, not on it. The side walls
  /// reach as far past the box as the blocks travel: a normal fault's hanging wall drops below the
  /// floor and moves out past its end (measured at scale 0.2 before: 889 grains below the floor, 37
  /// of them bulging out beside the side walls' lower edge).
  std::vector<ContainerPart> container(const Vec3& lo, const Vec3& hi, unsigned mask = 0b011111) const {
    validate();
    const auto s = shares(moving);
    const Vec3 v = offset.velocity_mps * slip_direction();
    auto parts = StrikeSlip::cut_box(lo, hi, mask, trace_x_m(lo.z()), 0.0, s.minus_x * v, s.plus_x * v, false);
    const Vec3 travel = (offset.total_m * slip_direction()).cwiseAbs();
    for (auto& p : parts) {
      // a rising hanging-wall floor passes over the foot wall's grains beside the fault: the floor
      // pieces hold only what is above them
      if (p.name.rfind("floor", 0) == 0) p.wall.reach_behind_m = 0.0;
      // the still side walls reach as far as the blocks travel
      if (p.name.rfind("side wall", 0) == 0) {
        p.wall.half_u_m += travel.dot(p.wall.u_axis.cwiseAbs());
        p.wall.half_v_m += travel.dot(p.wall.v_axis.cwiseAbs());
      }
    }
    // the step the fault opens at the floor: the face of the block that rises (or of the foot wall
    // the hanging wall drops from), in the fault plane below the floor's trace, as deep as the offset
    const double d = dip_deg * pi / 180.0;
    const Vec3 n(std::sin(d), 0.0, std::cos(d)), down_dip(std::cos(d), 0.0, -std::sin(d));
    const double length = 1.05 * offset.total_m;
    const Vec3 trace(trace_x_m(lo.z()), 0.5 * (lo.y() + hi.y()), lo.z());
    const bool hanging_rises = slip_direction().z() > 0.0;
    const Vec3 face_normal = hanging_rises ? Vec3(-n) : n;  // toward the block the face holds back
    const Vec3 face_velocity = hanging_rises ? Vec3(s.plus_x * v) : Vec3(s.minus_x * v);
    if (mask & (1u << walls::z_low)) {
      auto face = walls::Wall::rectangle(trace + 0.5 * length * down_dip, face_normal, Vec3::UnitY(), 0.5 * (hi.y() - lo.y()), 0.5 * length);
      face.reach_behind_m = 0.0;  // it holds the grains in front of it; those above the other block are behind it
      parts.push_back({face, face_velocity, hanging_rises ? "fault face (+x block)" : "fault face (-x block)"});
    }
    return parts;
  }
};

/// \brief Vertical dislocation: a vertical plane at x_f, the +x block moving up (paper 002).
struct VerticalDislocation {
  double fault_x_m = 0.0;
  Ramp offset;
  MovingBlock moving = MovingBlock::plus_x;

  DipSlip as_dip_slip() const { return {fault_x_m, 0.0, 90.0, Sense::reverse, offset, moving}; }
  void validate() const { as_dip_slip().validate(); }
  Vec3 displacement_m(const Vec3& x, double t_s) const { return as_dip_slip().displacement_m(x, t_s); }
  Vec3 velocity_mps(const Vec3& x, double t_s) const { return as_dip_slip().velocity_mps(x, t_s); }
  Vec3 pipe_end_displacement_m(const Vec3& end, double t_s) const { return displacement_m(end, t_s); }
  double duration_s() const { return offset.duration_s(); }
  std::vector<ContainerPart> container(const Vec3& lo, const Vec3& hi, unsigned mask = 0b011111) const {
    return as_dip_slip().container(lo, hi, mask);
  }
};

}  // namespace pipedem::ground
