#pragma once
/// \file
/// \brief Static solution of a pipe of fibre elements by Newton-Raphson (small displacements),
/// under load control or with prescribed displacements growing in increments.
#include <algorithm>
#include <sstream>
#include <vector>

#include "pipedem/beam/constrained_system.hpp"
#include "pipedem/beam/fibre_element.hpp"
#include "pipedem/beam/model.hpp"

namespace pipedem::beam {

/// \brief The pipe of `Model` (geometry, section, springs, prescribed DOFs) with fibre elements of
/// `Material`. solve_increment() takes the pipe from its committed state to the load f and the
/// prescribed values `u_prescribed`, iterating K_t du = f - f_int until the residual at the free DOFs
/// falls below `tolerance` times the larger of the load and the internal forces, then commits every
/// fibre's history.
template <class Material>
class FibrePipe {
 public:
  double tolerance = 1e-9;
  int max_iterations = 50;

  FibrePipe(const Model& m, const Material& material) : model_(m) {
    model_.validate();
    for (std::size_t e = 0; e < model_.elements.size(); ++e)
      elements_.emplace_back(model_.section, material, model_.material.shear_modulus_pa(),
                             model_.element_length_m(model_.elements[e]));
    u_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model_.dofs()));
  }

  /// Returns the number of Newton iterations; throws instability_error if it does not converge.
  int solve_increment(const Eigen::VectorXd& f, const Eigen::VectorXd& u_prescribed) {
    // The prescribed increment enters the first iteration through the tangent of the committed
    // state (so the whole pipe takes it, not just the elements at the moved DOFs); later
    // iterations correct the free DOFs only.
    Eigen::VectorXd u = u_, increment = Eigen::VectorXd::Zero(u_.size());
    for (const auto& p : model_.prescribed) {
      const auto g = Model::dof(p.node, p.dof);
      increment[g] = u_prescribed[g] - u_[g];
    }
    for (int it = 1; it <= max_iterations; ++it) {
      SparseMatrix kt;
      const Eigen::VectorXd fint = internal_force(u, &kt);
      const Eigen::VectorXd r = f - fint;
      Eigen::VectorXd r_free = r;
      for (const auto& p : model_.prescribed) r_free[Model::dof(p.node, p.dof)] = 0.0;
      // relative to the load and to the internal forces (the reactions, under displacement control)
      const double scale = std::max({f.norm(), fint.norm(), 1e-12});
      if (it > 1 && r_free.norm() <= tolerance * scale) {
        u_ = u;
        for (auto& e : elements_) e.commit();
        reaction_ = -r;
        return it - 1;
      }
      const ConstrainedSystem sys(kt, model_.prescribed);
      u += sys.solve(r, it == 1 ? increment : Eigen::VectorXd::Zero(u.size()));
    }
    std::ostringstream s;
    s << "Newton-Raphson did not converge in " << max_iterations << " iterations";
    throw instability_error(0, 0.0, "pipe", s.str());
  }

  const Eigen::VectorXd& displacements() const { return u_; }
  /// Reactions at the prescribed DOFs (and the residual elsewhere, ~0) of the last converged state.
  const Eigen::VectorXd& reactions() const { return reaction_; }
  const FibreElement<Material>& element(std::size_t e) const { return elements_[e]; }
  const Model& model() const { return model_; }

 private:
  /// Global internal force at u, and the tangent (springs included).
  Eigen::VectorXd internal_force(const Eigen::VectorXd& u, SparseMatrix* kt) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(u.size());
    std::vector<Eigen::Triplet<double>> t;
    for (std::size_t e = 0; e < elements_.size(); ++e) {
      const auto& el = model_.elements[e];
      const Mat12 tr = transformation(local_axes(model_.nodes_m.col(el[0]), model_.nodes_m.col(el[1])));
      Vec12 ug;
      for (int a = 0; a < 12; ++a) ug[a] = u[Model::dof(el[a / 6], a % 6)];
      Vec12 fl;
      Mat12 kl;
      elements_[e].respond(tr * ug, fl, kl);
      const Vec12 fg = tr.transpose() * fl;
      const Mat12 kg = tr.transpose() * kl * tr;
      for (int a = 0; a < 12; ++a) {
        f[Model::dof(el[a / 6], a % 6)] += fg[a];
        for (int b = 0; b < 12; ++b)
          if (kg(a, b) != 0.0) t.emplace_back(Model::dof(el[a / 6], a % 6), Model::dof(el[b / 6], b % 6), kg(a, b));
      }
    }
    for (const auto& s : model_.springs) {
      f[Model::dof(s.node, s.dof)] += s.stiffness * u[Model::dof(s.node, s.dof)];
      t.emplace_back(Model::dof(s.node, s.dof), Model::dof(s.node, s.dof), s.stiffness);
    }
    kt->resize(u.size(), u.size());
    kt->setFromTriplets(t.begin(), t.end());
    return f;
  }

  Model model_;
  std::vector<FibreElement<Material>> elements_;
  Eigen::VectorXd u_, reaction_;
};

}  // namespace pipedem::beam
