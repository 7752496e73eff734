#pragma once
/// \file
/// \brief A linear system with prescribed DOFs eliminated: K_ff u_f = f_f - K_fc u_c, factorised once
/// and reused while K does not change.
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <vector>

#include "pipedem/beam/model.hpp"

namespace pipedem::beam {

/// \brief Splits the DOFs into free and prescribed, factorises the free block (LDL^T of a sparse
/// symmetric matrix) and solves for any right-hand side and prescribed values.
class ConstrainedSystem {
 public:
  ConstrainedSystem(const SparseMatrix& k, const std::vector<Prescribed>& prescribed) {
    const auto n = k.rows();
    std::vector<int> kind(static_cast<std::size_t>(n), 0);
    for (const auto& p : prescribed) kind[static_cast<std::size_t>(Model::dof(p.node, p.dof))] = 1;
    free_to_global_.clear();
    fixed_to_global_.clear();
    global_slot_.assign(static_cast<std::size_t>(n), -1);
    for (Eigen::Index g = 0; g < n; ++g) {
      auto& v = kind[static_cast<std::size_t>(g)] ? fixed_to_global_ : free_to_global_;
      global_slot_[static_cast<std::size_t>(g)] = static_cast<Eigen::Index>(v.size());
      v.push_back(g);
    }
    std::vector<Eigen::Triplet<double>> ff, fc;
    for (int col = 0; col < k.outerSize(); ++col)
      for (SparseMatrix::InnerIterator it(k, col); it; ++it) {
        const auto r = it.row(), c = it.col();
        const bool rf = !kind[static_cast<std::size_t>(r)], cf = !kind[static_cast<std::size_t>(c)];
        if (rf && cf) ff.emplace_back(slot(r), slot(c), it.value());
        else if (rf) fc.emplace_back(slot(r), slot(c), it.value());
      }
    kff_.resize(static_cast<Eigen::Index>(free_to_global_.size()), static_cast<Eigen::Index>(free_to_global_.size()));
    kfc_.resize(static_cast<Eigen::Index>(free_to_global_.size()), static_cast<Eigen::Index>(fixed_to_global_.size()));
    kff_.setFromTriplets(ff.begin(), ff.end());
    kfc_.setFromTriplets(fc.begin(), fc.end());
    solver_.compute(kff_);
    if (solver_.info() != Eigen::Success)
      throw input_error("pipe stiffness", "singular", "a pipe held against rigid-body motion (fix or pin an end, or add springs)");
  }

  /// Solve with right-hand side f (global) and the prescribed DOFs at `values` (same order as the
  /// prescribed list given at construction, by global DOF). Returns the full vector u.
  Eigen::VectorXd solve(const Eigen::VectorXd& f, const Eigen::VectorXd& prescribed_global) const {
    Eigen::VectorXd ff(static_cast<Eigen::Index>(free_to_global_.size())), uc(static_cast<Eigen::Index>(fixed_to_global_.size()));
    for (std::size_t k = 0; k < free_to_global_.size(); ++k) ff[static_cast<Eigen::Index>(k)] = f[free_to_global_[k]];
    for (std::size_t k = 0; k < fixed_to_global_.size(); ++k) uc[static_cast<Eigen::Index>(k)] = prescribed_global[fixed_to_global_[k]];
    const Eigen::VectorXd uf = solver_.solve(ff - kfc_ * uc);
    Eigen::VectorXd u = prescribed_global;
    for (std::size_t k = 0; k < free_to_global_.size(); ++k) u[free_to_global_[k]] = uf[static_cast<Eigen::Index>(k)];
    return u;
  }

  /// Global vector with the prescribed values of `prescribed` at their DOFs and 0 elsewhere.
  static Eigen::VectorXd values(std::size_t dofs, const std::vector<Prescribed>& prescribed) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(dofs));
    for (const auto& p : prescribed) v[Model::dof(p.node, p.dof)] = p.value;
    return v;
  }

 private:
  Eigen::Index slot(Eigen::Index g) const { return global_slot_[static_cast<std::size_t>(g)]; }
  std::vector<Eigen::Index> free_to_global_, fixed_to_global_, global_slot_;
  SparseMatrix kff_, kfc_;
  Eigen::SimplicialLDLT<SparseMatrix> solver_;
};

/// \brief Linear static solution of the model under global load f (springs and prescribed DOFs
/// included).
inline Eigen::VectorXd solve_static(const Model& m, const Eigen::VectorXd& f) {
  m.validate();
  const ConstrainedSystem sys(m.stiffness(), m.prescribed);
  return sys.solve(f, ConstrainedSystem::values(m.dofs(), m.prescribed));
}

}  // namespace pipedem::beam
