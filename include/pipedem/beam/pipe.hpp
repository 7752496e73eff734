#pragma once
/// \file
/// \brief beam::Pipe<Element, Material, Kinematics, Solver>: the pipe composed from its policies.
/// One advance() takes it from t to t + dt under the loads at t + dt and the prescribed values at
/// t + dt; implicit solvers iterate Newton-Raphson to equilibrium and factorise only when the
/// effective tangent changed, the explicit one takes one central-difference step.
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "pipedem/beam/concepts.hpp"
#include "pipedem/beam/fibre_element.hpp"
#include "pipedem/beam/kinematics.hpp"
#include "pipedem/beam/linear_central_difference.hpp"
#include "pipedem/beam/model.hpp"
#include "pipedem/beam/solvers.hpp"
#include "pipedem/beam/tangent_system.hpp"
#include "pipedem/core/none.hpp"

namespace pipedem::beam {

/// \brief A pipe's energy account since its start [J]: kinetic + internal = load work + support
/// work - damping, exactly for Newmark's average acceleration (gamma 1/2, beta 1/4), whose velocity
/// and displacement updates make 1/2 v^T M v change by exactly the trapezoidal work of M a; other
/// gamma, beta show their numerical dissipation as balance_error_j().
struct PipeEnergy {
  double kinetic_j = 0;       ///< 1/2 v^T M v
  double internal_work_j = 0; ///< work of the internal forces: strain energy plus plastic dissipation
  double damping_j = 0;       ///< dissipated by the Rayleigh damping C v
  double load_work_j = 0;     ///< work of the applied loads (trapezoidal over each step)
  double support_work_j = 0;  ///< work of the reactions at the prescribed DOFs (ends moved by the ground)
  double balance_error_j() const { return kinetic_j + internal_work_j + damping_j - load_work_j - support_work_j; }
};

template <class Element, class Material, class Kinematics = SmallDisplacement, class Solver = Newmark>
class Pipe {
  static_assert(std::is_same_v<Element, EulerBernoulli>, "beam::Pipe: the element policy must be beam::EulerBernoulli");
  static_assert(check_fibre_material<Material>(), "beam::Pipe: see the FibreMaterial concept");
  static_assert(check_kinematics<Kinematics>(), "beam::Pipe: see the Kinematics concept");
  static_assert(check_pipe_solver<Solver>(), "beam::Pipe: see the PipeSolver concept");

 public:
  using element_type = FibreElement<Material>;
  using material_type = Material;
  using kinematics_type = Kinematics;
  using solver_type = Solver;
  /// Newton stops when the free-DOF residual is below tolerance times the largest of the load, the
  /// internal forces and the inertia forces.
  double tolerance = 1e-9;
  /// ...or when the work of the Newton correction is below energy_tolerance times the largest
  /// correction work of the step (Bathe 1996, sec. 8.4.4), which catches a residual at its
  /// round-off floor.
  double energy_tolerance = 1e-20;
  /// ...or when the correction is below displacement_tolerance times the displacement: short, stiff
  /// elements put a round-off floor under the residual (eps times 4 EI / L^2 per node) that the
  /// relative tests cannot see past, and a correction of 1e-10 of the displacement is converged.
  double displacement_tolerance = 1e-10;
  int max_iterations = 50;
  /// How many times a step may be halved when Newton fails (1024 substeps at most).
  int max_bisections = 10;

  /// `start_time_s`: the time of the initial state (a coupled scene's soil may have run before the
  /// pipe joins it); the prescribed histories are read from it on.
  Pipe(const Model& model, const Material& material, const Solver& solver = {}, double start_time_s = 0.0)
      : model_(model), solver_(solver), k_(model_), m_(model_), c_(model_), time_(start_time_s) {
    model_.validate();
    solver_.validate();
    check::finite("pipe start_time_s", start_time_s);
    const auto n = static_cast<Eigen::Index>(model_.dofs());
    for (std::size_t e = 0; e < model_.elements.size(); ++e) {
      const auto& el = model_.elements[e];
      geometry_.push_back({model_.nodes_m.col(el[0]), model_.nodes_m.col(el[1]), model_.element_length_m(el),
                           local_axes(model_.nodes_m.col(el[0]), model_.nodes_m.col(el[1]))});
      elements_.emplace_back(model_.section, material, model_.material.shear_modulus_pa(), geometry_.back().length_m);
    }
    element_force_.resize(elements_.size());
    element_tangent_.resize(elements_.size());
    u_ = v_ = a_ = reaction_ = f_int_ = load_ = committed_f_int_ = Eigen::VectorXd::Zero(n);
    rotation_.assign(model_.nodes(), Mat3::Identity());
    for (const auto& p : model_.prescribed) u_[Model::dof(p.node, p.dof)] = p.at(time_);
    if constexpr (Solver::dynamic) {
      const MassMatrix kind = [&] {
        if constexpr (Solver::implicit) return solver_.mass;
        else return MassMatrix::lumped;
      }();
      m_.set_zero();
      for (std::size_t e = 0; e < model_.elements.size(); ++e) m_.add_element(e, model_.element_mass_global(e, kind));
      // Rayleigh damping with the initial tangent
      assemble(u_, rotation_, f_int_, k_);
      c_.set_zero();
      const auto nnz = k_.matrix().nonZeros();
      for (Eigen::Index i = 0; i < nnz; ++i)
        c_.matrix().valuePtr()[i] =
            solver_.rayleigh_alpha_per_s * m_.matrix().valuePtr()[i] + solver_.rayleigh_beta_s * k_.matrix().valuePtr()[i];
    }
    if constexpr (Solver::implicit) solve_ = std::make_unique<FreeDofSolver<Kinematics::symmetric_tangent>>(k_.matrix(), model_.prescribed);
  }

  /// Advance by dt_s under the global loads f (forces [N], moments [N m], at t + dt).
  int advance(double dt_s, const Eigen::VectorXd& f) {
    none extra;
    return advance(dt_s, f, extra);
  }

  /// \brief The same with `extra` contributing internal forces and tangent at the nodes (soil
  /// springs): extra.add(time_s, u, f_int, tangent) and extra.commit() after convergence.
  template <class Extra>
  int advance(double dt_s, const Eigen::VectorXd& f, Extra& extra) {
    check::positive("pipe.dt_s", dt_s);
    if (f.size() != u_.size()) throw input_error("pipe load vector size", static_cast<double>(f.size()), "6 x nodes");
    if (!f.allFinite()) throw input_error("pipe load", "not finite", "finite forces and moments");
    int iterations = 0;
    if constexpr (Solver::implicit) iterations = implicit_step(dt_s, f, extra, 0);
    else {
      const double t1 = time_ + dt_s;
      explicit_step(dt_s, t1, f, model_.prescribed_at(t1), extra);
      time_ = t1;
    }
    load_ = f;
    ++steps_;
    return iterations;
  }

  double time_s() const { return time_; }
  std::size_t steps() const { return steps_; }
  /// Translations [m] and rotations (rad; for Corotational the sum of the spins) of every DOF.
  const Eigen::VectorXd& displacements() const { return u_; }
  const Eigen::VectorXd& velocities() const { return v_; }
  const Eigen::VectorXd& accelerations() const { return a_; }
  /// Reactions at the prescribed DOFs (the residual elsewhere, ~0) of the last converged state.
  const Eigen::VectorXd& reactions() const { return reaction_; }
  Vec3 node_position_m(index_t n) const { return model_.nodes_m.col(n) + u_.segment<3>(Model::dof(n, 0)); }
  /// The rotation of node n from its initial orientation.
  const Mat3& node_rotation(index_t n) const { return rotation_[n]; }
  const element_type& element(std::size_t e) const { return elements_[e]; }
  const Model& model() const { return model_; }
  /// \brief Start at rest in the shape `u0` (6 per node, as displacements() gives them): a pipe
  /// brought to rest under its loads elsewhere (a bed settled on it and saved), so that it does not
  /// start straight under the loads that bent it. The nodal triads turn by its rotations, the
  /// elements take the state it strains them to (elastic: a plastic history is not rebuilt),
  /// velocities and accelerations are zero. The prescribed DOFs must hold their values now.
  void start_deflected(const Eigen::VectorXd& u0) {
    if (u0.size() != u_.size()) throw input_error("pipe start displacements (size)", static_cast<double>(u0.size()), "6 per node: the size of displacements()");
    if (!u0.allFinite()) throw input_error("pipe start displacements", "not finite", "finite displacements and rotations");
    for (const auto& p : model_.prescribed) {
      const auto g = Model::dof(p.node, p.dof);
      if (std::abs(u0[g] - p.at(time_)) > 1e-9 * (1.0 + std::abs(u0[g])))
        throw input_error("pipe start displacement of prescribed DOF " + std::to_string(g), u0[g], "its prescribed value now, " + std::to_string(p.at(time_)));
    }
    u_.setZero();
    rotation_.assign(model_.nodes(), Mat3::Identity());
    apply(u_, rotation_, u0);
    assemble(u_, rotation_, f_int_, k_);
    for (auto& e : elements_) e.commit();
    committed_f_int_ = f_int_;
    v_.setZero();
    a_.setZero();
  }

  /// \brief New histories for the prescribed DOFs: the same DOFs in the same order (the solver's
  /// partition is kept), each giving the value it holds now. For a ground whose start is decided
  /// during the run (Simulator::start_ground_at).
  void set_prescribed_histories(const std::vector<Prescribed>& p) {
    if (p.size() != model_.prescribed.size()) throw input_error("pipe prescribed DOFs", static_cast<double>(p.size()), "as many as the model's, " + std::to_string(model_.prescribed.size()));
    for (std::size_t k = 0; k < p.size(); ++k) {
      const auto& was = model_.prescribed[k];
      if (p[k].node != was.node || p[k].dof != was.dof)
        throw input_error("pipe prescribed DOF " + std::to_string(k), static_cast<double>(Model::dof(p[k].node, p[k].dof)),
                          "the model's DOF " + std::to_string(Model::dof(was.node, was.dof)));
      const double now = u_[Model::dof(was.node, was.dof)], next = p[k].at(time_);
      if (std::abs(next - now) > 1e-9 * (1.0 + std::abs(now)))  // [m] or [rad]: a ramp evaluated at its start may leave 1e-12
        throw input_error("pipe prescribed value at t = " + std::to_string(time_) + " s, DOF " + std::to_string(Model::dof(was.node, was.dof)), next,
                          "the value it holds now, " + std::to_string(now));
    }
    model_.prescribed = p;
  }
  std::size_t factorisations() const {
    if constexpr (Solver::implicit) return solve_->factorisations();
    else return 0;
  }
  const Solver& solver() const { return solver_; }
  /// \brief The state that evolves (displacements, velocities, accelerations, nodal triads, the
  /// elements' plastic history, time), for checkpoints. Read into a pipe set up from the same model.
  template <class Archive>
  void state(Archive& ar) {
    ar(u_, v_, a_, reaction_, f_int_, load_, rotation_, geometry_, elements_, last_iterations_, time_, steps_, committed_f_int_,
       energy_.internal_work_j, energy_.damping_j, energy_.load_work_j, energy_.support_work_j);
  }

  /// The energy account since the start (PipeEnergy).
  PipeEnergy energy() const {
    PipeEnergy e = energy_;
    if constexpr (Solver::dynamic) e.kinetic_j = 0.5 * v_.dot(m_.matrix() * v_);
    return e;
  }

  /// The explicit solver's stable step [s] for the initial tangent and lumped mass, damping included.
  double stable_step_s() const requires(!Solver::implicit) {
    return LinearCentralDifference::stable_step_s(k_.matrix(), m_.matrix(), solver_.rayleigh_alpha_per_s,
                                                  solver_.rayleigh_beta_s, model_.prescribed);
  }

 private:
  /// Internal forces and tangent at (u, rotations), springs included.
  /// Each element responds on its own (in parallel when there are enough of them: the elements'
  /// responses, their fibre sections and corotational frames, are most of a pipe step), and the
  /// responses are summed in element order, so the result has the same bits for any thread count.
  void assemble(const Eigen::VectorXd& u, const std::vector<Mat3>& rot, Eigen::VectorXd& fint, PatternMatrix& k) {
    const auto count = static_cast<std::ptrdiff_t>(elements_.size());
#pragma omp parallel for schedule(static) if (count >= parallel_elements)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
      const auto e = static_cast<std::size_t>(i);
      const auto& el = model_.elements[e];
      Vec12 d;
      d.segment<6>(0) = u.segment<6>(Model::dof(el[0], 0));
      d.segment<6>(6) = u.segment<6>(Model::dof(el[1], 0));
      Kinematics::respond(elements_[e], geometry_[e], d, rot[el[0]], rot[el[1]], element_force_[e], element_tangent_[e]);
    }
    fint.setZero();
    k.set_zero();
    for (std::size_t e = 0; e < elements_.size(); ++e) {
      const auto& el = model_.elements[e];
      fint.segment<6>(Model::dof(el[0], 0)) += element_force_[e].segment<6>(0);
      fint.segment<6>(Model::dof(el[1], 0)) += element_force_[e].segment<6>(6);
      k.add_element(e, element_tangent_[e]);
    }
    for (const auto& s : model_.springs) {
      const auto g = Model::dof(s.node, s.dof);
      fint[g] += s.stiffness * u[g];
      k.add_diagonal(g, s.stiffness);
    }
  }

  /// Add a correction du: translations add; rotations add to the pseudo-vector and, for finite
  /// rotations, turn each nodal triad by exp(skew(w)).
  void apply(Eigen::VectorXd& u, std::vector<Mat3>& rot, const Eigen::VectorXd& du) const {
    u += du;
    if constexpr (Kinematics::finite_rotations)
      for (std::size_t n = 0; n < rot.size(); ++n) rot[n] = rotation_exp(du.segment<3>(Model::dof(static_cast<index_t>(n), 3))) * rot[n];
  }

  template <class Extra>
  void add_extra(Extra& extra, double t1, const Eigen::VectorXd& u) {
    if constexpr (!std::is_same_v<Extra, none>) extra.add(t1, u, f_int_, k_);
  }

  /// \brief Newton at t + dt; if it fails, the step is cut in two halves (loads interpolated from the
  /// last step's), down to max_bisections levels: elastic-perfectly plastic springs can make Newton
  /// cycle between their two branches on a large increment.
  template <class Extra>
  int implicit_step(double dt, const Eigen::VectorXd& f, Extra& extra, int level) {
    const double t1 = time_ + dt;
    if (newton(dt, t1, f, model_.prescribed_at(t1), extra, last_iterations_)) {
      time_ = t1;
      return last_iterations_;
    }
    if (level >= max_bisections) {
      std::ostringstream s;
      s << "Newton-Raphson did not converge in " << max_iterations << " iterations, with the step cut " << level
        << " times to " << dt << " s";
      throw instability_error(steps_, t1, "pipe", s.str());
    }
    const Eigen::VectorXd start = load_;
    const Eigen::VectorXd middle = 0.5 * (start + f);
    int n = implicit_step(0.5 * dt, middle, extra, level + 1);
    load_ = middle;
    n += implicit_step(0.5 * dt, f, extra, level + 1);
    load_ = start;
    return n;
  }

  /// Newton iterations to equilibrium at t1; false (state untouched) if they do not converge.
  template <class Extra>
  bool newton(double dt, double t1, const Eigen::VectorXd& f, const Eigen::VectorXd& target, Extra& extra, int& iterations) {
    Eigen::VectorXd u = u_, du_held = Eigen::VectorXd::Zero(u_.size()), v, a;
    for (const auto g : solve_->held()) du_held[g] = target[g] - u_[g];
    std::vector<Mat3> rot = rotation_;
    double work_ref = 0.0;
    double nb = 1.0, ng = 0.5;
    if constexpr (Solver::dynamic) {
      nb = solver_.beta;
      ng = solver_.gamma;
    }
    const double c0 = 1.0 / (nb * dt * dt), c1 = ng / (nb * dt), c2 = 1.0 / (nb * dt), c3 = 0.5 / nb - 1.0;
    for (int it = 0; it <= max_iterations; ++it) {
      assemble(u, rot, f_int_, k_);
      add_extra(extra, t1, u);
      Eigen::VectorXd r = f - f_int_;
      double scale = std::max({f.norm(), f_int_.norm(), 1e-30});
      if constexpr (Solver::dynamic) {
        a = c0 * (u - u_) - c2 * v_ - c3 * a_;
        v = v_ + dt * ((1.0 - ng) * a_ + ng * a);
        // a prescribed DOF moves as its history says: the Newmark relations would make a sudden
        // velocity ring with a growing acceleration (+-4 n v / dt at average acceleration)
        const double h = 0.5 * dt;
        for (const auto& p : model_.prescribed) {
          const auto g = Model::dof(p.node, p.dof);
          const double before = p.at(t1 - h), now = p.at(t1), after = p.at(t1 + h);
          v[g] = (after - before) / (2.0 * h);
          a[g] = (after - 2.0 * now + before) / (h * h);
        }
        const Eigen::VectorXd inertia = m_.matrix() * a + c_.matrix() * v;
        r -= inertia;
        scale = std::max(scale, inertia.norm());
        const auto nnz = k_.matrix().nonZeros();
        double* kv = k_.matrix().valuePtr();
        for (Eigen::Index i = 0; i < nnz; ++i) kv[i] += c0 * m_.matrix().valuePtr()[i] + c1 * c_.matrix().valuePtr()[i];
      }
      Eigen::VectorXd r_free = r;
      for (const auto g : solve_->held()) r_free[g] = 0.0;
      bool converged = it > 0 && r_free.norm() <= tolerance * scale;
      Eigen::VectorXd du;
      if (!converged) {
        solve_->factorise(k_.matrix());
        du = solve_->solve(r, it == 0 ? du_held : Eigen::VectorXd::Zero(u.size()));
        // Bathe's energy test: the correction's work against the residual, relative to the largest
        // so far; it ends the iteration when the residual sits at its round-off floor
        const double work = std::abs(du.dot(r_free));
        work_ref = std::max(work_ref, work);
        converged = it > 0 && (work <= energy_tolerance * work_ref || du.norm() <= displacement_tolerance * u.norm());
      }
      if (converged) {
        // the step's work, trapezoidal in the forces (Newmark's average acceleration makes the
        // kinetic energy change by exactly that of M a)
        const Eigen::VectorXd du_step = u - u_;
        energy_.load_work_j += 0.5 * (load_ + f).dot(du_step);
        energy_.internal_work_j += 0.5 * (committed_f_int_ + f_int_).dot(du_step);
        energy_.support_work_j += 0.5 * support_power(reaction_, -r, du_step);
        if constexpr (Solver::dynamic) energy_.damping_j += 0.5 * (c_.matrix() * (v_ + v)).dot(du_step);
        committed_f_int_ = f_int_;
        u_ = u;
        rotation_ = rot;
        if constexpr (Solver::dynamic) {
          v_ = v;
          a_ = a;
        }
        reaction_ = -r;
        for (auto& e : elements_) e.commit();
        if constexpr (!std::is_same_v<Extra, none>) extra.commit();
        iterations = it;
        return true;
      }
      apply(u, rot, du);
      if (!u.allFinite()) break;
    }
    return false;
  }

  template <class Extra>
  void explicit_step(double dt, double t1, const Eigen::VectorXd& f, const Eigen::VectorXd& target, Extra& extra) {
    if (steps_ == 0) {
      const double limit = stable_step_s();
      if (dt > limit && !solver_.force) {
        std::ostringstream s;
        s << "<= " << limit << " s, the stable limit of the pipe's highest mode with its Rayleigh damping";
        throw input_error("central_difference.dt_s", dt, s.str());
      }
      inv_mass_ = m_.matrix().diagonal().cwiseInverse();
    }
    assemble(u_, rotation_, f_int_, k_);
    add_extra(extra, time_, u_);
    const Eigen::VectorXd rhs = f - f_int_ - c_.matrix() * v_;
    v_ += dt * inv_mass_.cwiseProduct(rhs);
    for (const auto& p : model_.prescribed) {
      const auto g = Model::dof(p.node, p.dof);
      v_[g] = (target[g] - u_[g]) / dt;
    }
    // the step's work at this step's forces over the displacement dt v^{n+1/2}
    {
      const Eigen::VectorXd du_step = dt * v_;
      energy_.load_work_j += f.dot(du_step);
      energy_.internal_work_j += f_int_.dot(du_step);
      energy_.support_work_j += 0.5 * support_power(-rhs, -rhs, du_step);
      energy_.damping_j += (c_.matrix() * v_).dot(du_step);
    }
    reaction_ = -rhs;
    apply(u_, rotation_, dt * v_);
    for (auto& e : elements_) e.commit();
    if constexpr (!std::is_same_v<Extra, none>) extra.commit();
    if (!u_.allFinite()) {
      for (index_t n = 0; n < model_.nodes(); ++n)
        if (!u_.segment<6>(Model::dof(n, 0)).allFinite())
          throw instability_error(steps_ + 1, t1, "pipe node " + std::to_string(n), "displacement not finite");
    }
  }

  /// Half the work of the reactions before and after over the prescribed DOFs' displacement (the
  /// reaction vector is a residual elsewhere).
  double support_power(const Eigen::VectorXd& before, const Eigen::VectorXd& after, const Eigen::VectorXd& du) const {
    double w = 0.0;
    for (const auto& p : model_.prescribed) {
      const auto g = Model::dof(p.node, p.dof);
      w += (before[g] + after[g]) * du[g];
    }
    return w;
  }

  Model model_;
  Solver solver_;
  PipeEnergy energy_{};
  std::vector<ElementGeometry> geometry_;
  std::vector<element_type> elements_;
  std::vector<Vec12> element_force_;  // each element's response in the last assembly
  std::vector<Mat12> element_tangent_;
  static constexpr std::ptrdiff_t parallel_elements = 8;  // fewer: a parallel region costs more than it saves
  PatternMatrix k_, m_, c_;
  std::unique_ptr<FreeDofSolver<Kinematics::symmetric_tangent>> solve_;
  Eigen::VectorXd u_, v_, a_, reaction_, f_int_, inv_mass_, load_, committed_f_int_;
  int last_iterations_ = 0;
  std::vector<Mat3> rotation_;
  double time_ = 0.0;
  std::size_t steps_ = 0;
};

}  // namespace pipedem::beam
