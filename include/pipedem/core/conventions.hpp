#pragma once
/// \file
/// \brief Axes and signs shared by every part of pipedem (docs/conventions.md says the same).
///
/// - x along the pipeline, y horizontal across it, z up; gravity along -z. SI units.
/// - Contact normals point from the second body of a pair to the first; a positive normal force
///   pushes the bodies apart (compression positive at contacts).
/// - Strain and axial force in the pipe: tension positive.
#include "pipedem/core/types.hpp"

namespace pipedem::conventions {
inline constexpr int axis_along_pipe = 0;  ///< x
inline constexpr int axis_across = 1;      ///< y
inline constexpr int axis_up = 2;          ///< z
inline constexpr double standard_gravity_mps2 = 9.81;
inline Vec3 gravity(double g_mps2 = standard_gravity_mps2) { return Vec3(0.0, 0.0, -g_mps2); }
}  // namespace pipedem::conventions
