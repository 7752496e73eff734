#pragma once
/// \file
/// \brief Finite rotations: the exponential and logarithm of SO(3) and the inverse of the left
/// Jacobian, which maps a small rotation applied on the left to the change of the rotation vector
/// (Argyris 1982; Barfoot 2017, sec. 7.1.3).
#include <Eigen/Core>
#include <cmath>

#include "pipedem/core/types.hpp"

namespace pipedem::beam {

/// The skew matrix of w: skew(w) x = w x x.
inline Eigen::Matrix3d skew(const Vec3& w) {
  Eigen::Matrix3d s;
  s << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return s;
}

/// exp(skew(w)) by the Rodrigues formula, with the series below 1e-4 rad.
inline Eigen::Matrix3d rotation_exp(const Vec3& w) {
  const double t2 = w.squaredNorm();
  const Eigen::Matrix3d s = skew(w);
  double a, b;  // sin t / t, (1 - cos t) / t^2
  if (t2 < 1e-8) {
    a = 1.0 - t2 / 6.0;
    b = 0.5 - t2 / 24.0;
  } else {
    const double t = std::sqrt(t2);
    a = std::sin(t) / t;
    b = (1.0 - std::cos(t)) / t2;
  }
  return Eigen::Matrix3d::Identity() + a * s + b * s * s;
}

/// The rotation vector of r, |w| in [0, pi] (through Eigen's quaternion, which is accurate near 0 and pi).
inline Vec3 rotation_log(const Eigen::Matrix3d& r) {
  Eigen::Quaterniond q(r);
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Vec3 v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;
  return (2.0 * std::atan2(s, q.w()) / s) * v;
}

/// c(t) = (1 - (t/2) cot(t/2)) / t^2, the inverse left Jacobian's coefficient of skew(w)^2, from t^2.
inline double inverse_left_jacobian_c(double t2) {
  if (t2 < 1e-6) return 1.0 / 12.0 + t2 / 720.0;
  const double t = std::sqrt(t2);
  return (1.0 - 0.5 * t / std::tan(0.5 * t)) / t2;
}

/// c'(t) / t, from t^2. The closed form cancels to t^4 / 360 in its numerator, so below t = 0.1 the
/// series of (t/2) cot(t/2) (1 - t^2/12 - t^4/720 - t^6/30240 - t^8/1209600) is used instead.
inline double inverse_left_jacobian_c_rate(double t2) {
  if (t2 < 1e-2) return 1.0 / 360.0 + t2 / 7560.0 + t2 * t2 / 201600.0;
  const double t = std::sqrt(t2), h = 0.5 * t, cot = 1.0 / std::tan(h), sin_h = std::sin(h);
  const double g = 1.0 - h * cot, dg_dt = 0.5 * (h / (sin_h * sin_h) - cot);
  return (dg_dt * t - 2.0 * g) / (t2 * t2);
}

/// \brief Inverse left Jacobian: exp(skew(d)) exp(skew(w)) = exp(skew(w + J^-1(w) d)) to first order,
/// J^-1 = I - skew(w)/2 + (1 - (t/2) cot(t/2)) / t^2 skew(w)^2, t = |w|.
inline Eigen::Matrix3d inverse_left_jacobian(const Vec3& w) {
  const Eigen::Matrix3d s = skew(w);
  return Eigen::Matrix3d::Identity() - 0.5 * s + inverse_left_jacobian_c(w.squaredNorm()) * s * s;
}

/// \brief The change of J^-T(w) p as w changes by dw at fixed p: with J^-T p = p + w x p / 2 +
/// c(t) w x (w x p), it is dw x p / 2 + (c'(t)/t)(w . dw) w x (w x p) + c (dw x (w x p) + w x (dw x p)).
/// Set up once per (w, p), so that the coefficients are not recomputed for each dw.
class InverseLeftJacobianTransposeChange {
 public:
  InverseLeftJacobianTransposeChange(const Vec3& w, const Vec3& p)
      : w_(w), p_(p), wp_(w.cross(p)), wwp_(w.cross(wp_)), c_(inverse_left_jacobian_c(w.squaredNorm())),
        rate_(inverse_left_jacobian_c_rate(w.squaredNorm())) {}
  Vec3 operator()(const Vec3& dw) const {
    return 0.5 * dw.cross(p_) + (rate_ * w_.dot(dw)) * wwp_ + c_ * (dw.cross(wp_) + w_.cross(dw.cross(p_)));
  }

 private:
  Vec3 w_, p_, wp_, wwp_;
  double c_, rate_;
};

}  // namespace pipedem::beam
