#pragma once
// Natural frequencies of a beam model from the dense generalised eigenproblem K x = w^2 M x over a
// chosen set of DOFs (an independent method: no solver of the library is involved). Shared by the
// beam tests and bench/accuracy.
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <pipedem/beam.hpp>

#include <vector>

namespace pipedem::test {

/// Angular frequencies [rad/s], ascending, of the stiffness k and mass mm restricted to `dofs`.
inline Eigen::VectorXd frequencies_over(const beam::SparseMatrix& k, const beam::SparseMatrix& mm, const std::vector<Eigen::Index>& dofs) {
  const Eigen::MatrixXd kd = Eigen::MatrixXd(k), md = Eigen::MatrixXd(mm);
  const auto n = static_cast<Eigen::Index>(dofs.size());
  Eigen::MatrixXd kp(n, n), mp(n, n);
  for (Eigen::Index a = 0; a < n; ++a)
    for (Eigen::Index b = 0; b < n; ++b) {
      kp(a, b) = kd(dofs[a], dofs[b]);
      mp(a, b) = md(dofs[a], dofs[b]);
    }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(kp, mp, Eigen::EigenvaluesOnly);
  return es.eigenvalues().cwiseSqrt();
}

/// Bending frequencies in the x-z plane of a cantilever along x held at node 0: the (u_z, theta_y)
/// DOFs of the other nodes.
inline Eigen::VectorXd planar_cantilever_frequencies(const beam::Model& m, beam::MassMatrix kind) {
  std::vector<Eigen::Index> d;
  for (index_t node = 1; node < m.nodes(); ++node)
    for (int dof : {2, 4}) d.push_back(beam::Model::dof(node, dof));
  return frequencies_over(m.stiffness(), m.mass(kind), d);
}

}  // namespace pipedem::test
