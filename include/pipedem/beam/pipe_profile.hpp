#pragma once
/// \file
/// \brief Profiles along a pipe: at each element's three sections, the position along the pipe,
/// displacement, axial force, bending moments, axial strain at crown, invert and springlines and
/// the largest equivalent plastic strain; written to CSV with units in the header.
#include <filesystem>
#include <string>
#include <vector>

#include "pipedem/beam/fibre_element.hpp"
#include "pipedem/core/errors.hpp"
#include "pipedem/beam/model.hpp"
#include "pipedem/io/csv.hpp"

namespace pipedem::beam {

/// One section of the profile (signs of ARCHITECTURE.md, Conventions).
struct ProfilePoint {
  std::size_t element;
  double s;               ///< fraction along the element
  double x_m;             ///< distance along the undeformed pipe from node 0
  Vec3 displacement_m;    ///< interpolated linearly between the nodes
  double axial_force_n, moment_y_nm, moment_z_nm;
  double crown_strain, invert_strain, springline_plus_y_strain, springline_minus_y_strain;
  double equivalent_plastic_strain;
};

/// \brief The profile of a pipe (any beam::Pipe) at its last converged state.
template <class P>
std::vector<ProfilePoint> pipe_profile(const P& pipe) {
  const auto& m = pipe.model();
  const auto& u = pipe.displacements();
  std::vector<ProfilePoint> out;
  double x0 = 0.0;
  for (std::size_t e = 0; e < m.elements.size(); ++e) {
    const auto& el = m.elements[e];
    const double l = m.element_length_m(el);
    const auto& element = pipe.element(e);
    for (int g = 0; g < 3; ++g) {
      const double s = P::element_type::points[static_cast<std::size_t>(g)];
      const auto& strain = element.strain(g);
      const auto f = element.section(g).forces(strain);
      const auto surf = element.section(g).surface_strains(strain);
      const Vec3 d = (1.0 - s) * u.template segment<3>(Model::dof(el[0], 0)) + s * u.template segment<3>(Model::dof(el[1], 0));
      out.push_back({e, s, x0 + s * l, d, f.axial_n, f.moment_y_nm, f.moment_z_nm, surf.crown, surf.invert,
                     surf.springline_plus_y, surf.springline_minus_y, element.section(g).max_equivalent_plastic_strain()});
    }
    x0 += l;
  }
  return out;
}

/// \brief What changed along a pipe since `reference` (its profile at an earlier state, the same
/// sections): displacements, forces, moments and surface strains as differences, what strain gauges
/// zeroed at that state read; the plastic strain stays the current one.
inline std::vector<ProfilePoint> profile_change(std::vector<ProfilePoint> now, const std::vector<ProfilePoint>& reference) {
  if (now.size() != reference.size()) throw input_error("profile_change reference size", static_cast<double>(reference.size()),
                                                        "the sections of the current profile: " + std::to_string(now.size()));
  for (std::size_t k = 0; k < now.size(); ++k) {
    auto& p = now[k];
    const auto& r = reference[k];
    p.displacement_m -= r.displacement_m;
    p.axial_force_n -= r.axial_force_n;
    p.moment_y_nm -= r.moment_y_nm;
    p.moment_z_nm -= r.moment_z_nm;
    p.crown_strain -= r.crown_strain;
    p.invert_strain -= r.invert_strain;
    p.springline_plus_y_strain -= r.springline_plus_y_strain;
    p.springline_minus_y_strain -= r.springline_minus_y_strain;
  }
  return now;
}

/// Write a profile to `path` (CSV, replaced atomically); `time_s` goes in the first column.
inline void write_profile(const std::filesystem::path& path, double time_s, const std::vector<ProfilePoint>& profile) {
  io::CsvTable t(path, {"time_s", "element", "x_m", "u_x_m", "u_y_m", "u_z_m", "axial_force_n", "moment_y_nm", "moment_z_nm",
                        "crown_strain", "invert_strain", "springline_plus_y_strain", "springline_minus_y_strain",
                        "equivalent_plastic_strain"});
  for (const auto& p : profile)
    t.add({time_s, static_cast<double>(p.element), p.x_m, p.displacement_m.x(), p.displacement_m.y(), p.displacement_m.z(),
           p.axial_force_n, p.moment_y_nm, p.moment_z_nm, p.crown_strain, p.invert_strain, p.springline_plus_y_strain,
           p.springline_minus_y_strain, p.equivalent_plastic_strain});
  t.write();
}

/// Write the pipe's profile to `path` (write_profile at the pipe's time).
template <class P>
void write_pipe_profile(const std::filesystem::path& path, const P& pipe) {
  write_profile(path, pipe.time_s(), pipe_profile(pipe));
}

}  // namespace pipedem::beam
