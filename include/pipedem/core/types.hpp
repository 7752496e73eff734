#pragma once
/// \file
/// \brief Eigen aliases used throughout. SI units everywhere.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <cstdint>

/// Forces inlining of the small functions of the per-contact kernel (GCC and Clang).
#if defined(__GNUC__)
#define PIPEDEM_INLINE inline __attribute__((always_inline))
#define PIPEDEM_NOINLINE __attribute__((noinline))
#else
#define PIPEDEM_INLINE inline
#define PIPEDEM_NOINLINE
#endif

namespace pipedem {
using Vec3 = Eigen::Vector3d;
using Mat3X = Eigen::Matrix3Xd;
using VecX = Eigen::VectorXd;
using index_t = std::uint32_t;  ///< particle index (a position in the arrays, changes on reordering)
using id_t = std::uint32_t;     ///< permanent particle id (keys contact histories)
inline constexpr double pi = 3.14159265358979323846;

/// \brief Rounds each component of `v` where it stands: the compiler cannot fuse the products that
/// made it into a later sum. With FMA hardware GCC fuses a product into the add that uses it
/// (-ffp-contract=fast, its default), so a value one path adds to a sum at once and another stores
/// to add later would be rounded once in the first and twice in the second. Without FMA (generic
/// x86-64) nothing is fused and this does nothing. x and y go as one packed pair, as the compiler
/// holds them (one barrier per component would unpack them: 8 % slower on the settle scene).
PIPEDEM_INLINE void round_here([[maybe_unused]] Vec3& v) {
#if defined(__GNUC__) && defined(__FMA__) && (defined(__x86_64__) || defined(__i386__))
  using pair_t = double __attribute__((vector_size(16)));
  pair_t xy = {v[0], v[1]};
  asm("" : "+x"(xy));
  v[0] = xy[0];
  v[1] = xy[1];
  asm("" : "+x"(v[2]));
#elif defined(__GNUC__) && defined(__aarch64__)
  for (int a = 0; a < 3; ++a) asm("" : "+w"(v[a]));
#endif
}
}  // namespace pipedem
