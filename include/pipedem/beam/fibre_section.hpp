#pragma once
/// \file
/// \brief A fibre section: the fibres of an annular section, each with a uniaxial material and its
/// history; section forces and tangent from axial strain and the two curvatures.
#include <Eigen/Core>
#include <type_traits>
#include <vector>

#include "pipedem/beam/linear_elastic.hpp"
#include "pipedem/beam/section.hpp"

namespace pipedem::beam {

/// Generalised section strains: axial strain at the centroid and curvatures (kappa_y, kappa_z)
/// with fibre strain eps = eps_0 - z kappa_y - y kappa_z, so that M_y = EI kappa_y and
/// sigma = N/A - M_y z / I - M_z y / I for an elastic section (ARCHITECTURE.md, Conventions:
/// M_y > 0 stretches the invert).
struct SectionStrain {
  double axial = 0.0, kappa_y_per_m = 0.0, kappa_z_per_m = 0.0;
};

/// Section forces: N (tension positive) [N], M_y, M_z [N m], and the 3 x 3 tangent d(N, M_y, M_z)/d(eps_0, kappa_y, kappa_z).
struct SectionForces {
  double axial_n = 0.0, moment_y_nm = 0.0, moment_z_nm = 0.0;
  Eigen::Matrix3d tangent = Eigen::Matrix3d::Zero();
};

/// \brief Fibres of `section` with material `Material` (respond(strain, state) -> {stress, tangent}).
template <class Material>
class FibreSection {
 public:
  FibreSection(const AnnularSection& s, const Material& m)
      : section_(s), material_(m), fibres_(std::is_same_v<Material, LinearElastic> ? std::vector<Fibre>{} : s.fibres()) {
    section_.validate();
    material_.validate();
    committed_.assign(fibres_.size(), typename Material::State{});
    trial_ = committed_;
  }

  /// Forces at the given strains from the committed history (the trial history is kept apart).
  SectionForces respond(const SectionStrain& e) { return evaluate(e, &trial_); }
  /// The same without touching the trial history (outputs of a converged state).
  SectionForces forces(const SectionStrain& e) const { return evaluate(e, nullptr); }
  /// Accept the trial history of the last respond() (the step converged).
  void commit() { committed_ = trial_; }
  /// The fibres' committed material states (plastic strain, back stress), fibre by fibre.
  const std::vector<typename Material::State>& committed() const { return committed_; }
  /// The fibres' plastic history, for checkpoints.
  template <class Archive>
  void state(Archive& ar) {
    ar(committed_, trial_);
  }

  /// Axial strain at the outer surface: crown (+z), invert (-z), springlines (+y, -y).
  struct SurfaceStrains {
    double crown, invert, springline_plus_y, springline_minus_y;
  };
  SurfaceStrains surface_strains(const SectionStrain& e) const {
    const double r = 0.5 * section_.outer_diameter_m;
    return {e.axial - r * e.kappa_y_per_m, e.axial + r * e.kappa_y_per_m, e.axial - r * e.kappa_z_per_m,
            e.axial + r * e.kappa_z_per_m};
  }
  double max_equivalent_plastic_strain() const {
    double m = 0.0;
    for (const auto& s : committed_)
      if constexpr (requires { s.equivalent_plastic_strain; }) m = std::max(m, s.equivalent_plastic_strain);
    return m;
  }
  std::size_t fibre_count() const { return fibres_.size(); }

 private:
  SectionForces evaluate(const SectionStrain& e, std::vector<typename Material::State>* trial) const {
    SectionForces f;
    if constexpr (std::is_same_v<Material, LinearElastic>) {
      // an elastic section needs no fibres: N = EA eps_0, M = EI kappa exactly
      const double ea = material_.young_modulus_pa * section_.area_m2();
      const double ei = material_.young_modulus_pa * section_.second_moment_m4();
      f.axial_n = ea * e.axial;
      f.moment_y_nm = ei * e.kappa_y_per_m;
      f.moment_z_nm = ei * e.kappa_z_per_m;
      f.tangent.diagonal() << ea, ei, ei;
      return f;
    }
    for (std::size_t k = 0; k < fibres_.size(); ++k) {
      const auto& fb = fibres_[k];
      typename Material::State state = committed_[k];
      const auto r = material_.respond(e.axial - fb.z_m * e.kappa_y_per_m - fb.y_m * e.kappa_z_per_m, state);
      if (trial) (*trial)[k] = state;
      f.axial_n += r.stress_pa * fb.area_m2;
      f.moment_y_nm -= r.stress_pa * fb.z_m * fb.area_m2;
      f.moment_z_nm -= r.stress_pa * fb.y_m * fb.area_m2;
      const Eigen::Vector3d b(1.0, -fb.z_m, -fb.y_m);
      f.tangent += r.tangent_pa * fb.area_m2 * b * b.transpose();
    }
    return f;
  }
  AnnularSection section_;
  Material material_;
  std::vector<Fibre> fibres_;
  std::vector<typename Material::State> committed_, trial_;
};

}  // namespace pipedem::beam
