#pragma once
/// \file
/// \brief Eigen aliases used throughout. SI units everywhere.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <cstdint>

/// Forces inlining of the small functions of the per-contact kernel (GCC and Clang).
#if defined(__GNUC__)
#define PIPEDEM_INLINE inline __attribute__((always_inline))
#else
#define PIPEDEM_INLINE inline
#endif

namespace pipedem {
using Vec3 = Eigen::Vector3d;
using Mat3X = Eigen::Matrix3Xd;
using VecX = Eigen::VectorXd;
using index_t = std::uint32_t;  ///< particle index (a position in the arrays, changes on reordering)
using id_t = std::uint32_t;     ///< permanent particle id (keys contact histories)
inline constexpr double pi = 3.14159265358979323846;
}  // namespace pipedem
