#pragma once
/// \file
/// \brief pipedem::Simulator<Soil, Pipe, Ground> for a DEM soil: particles in a container whose
/// parts the ground movement drives, around a finite-element pipe whose ends follow the ground.
/// `none` in the Pipe or Ground slot removes that physics at compile time: Simulator<Soil, none,
/// none> is the bare DEM soil with no pipe storage, no contact pass and no wall updates.
///
/// One step: the container parts take their velocities; the soil steps, and after its own forces
/// the pipe contacts add theirs (at the pipe's state extrapolated to the force time); the loads on
/// the pipe are summed; every `beam_every` steps the pipe advances by beam_every dt under their
/// average (an implicit Newmark step, or an explicit one where the pipe's stable step allows).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <utility>
#include <vector>

#include "pipedem/beam/pipe.hpp"
#include "pipedem/core/none.hpp"
#include "pipedem/coupling/pipe_contacts.hpp"
#include "pipedem/coupling/pipe_start.hpp"
#include "pipedem/dem/soil.hpp"
#include "pipedem/ground/concepts.hpp"
#include "pipedem/ground/still.hpp"
#include "pipedem/io/atomic_file.hpp"
#include "pipedem/io/checkpoint_file.hpp"
#include "pipedem/io/progress.hpp"
#include "pipedem/io/state_archive.hpp"
#include "pipedem/io/stop_signal.hpp"
#include "pipedem/pipe_ends.hpp"

namespace pipedem {

/// \brief The pipe of a coupled scene: its model (geometry, section, springs), fibre material,
/// solver parameters, how its ends are held, the pipe surface's contact law, and how often it steps.
template <class Pipe, class Law, class Rolling>
struct PipeSetup {
  beam::Model model;
  typename Pipe::material_type material;
  typename Pipe::solver_type solver{};
  PipeEnds ends{};
  Law surface_law{};  ///< particle-pipe contacts (the pipe's friction, stiffness)
  [[no_unique_address]] Rolling surface_rolling{};
  int beam_every = 0;          ///< DEM steps per pipe step; 0: chosen from the contact stiffness
  bool self_weight = true;     ///< add the pipe's weight rho A g as nodal loads
  double assumed_contacts_per_node = 0.0;  ///< for the time step and beam_every; 0: surface / grain area
  /// Stiffness [N/m] of each node's contact with the soil's walls that run along the pipe (those
  /// whose normal is within 60 deg of square to the node's element: the floor, the side walls, not
  /// the end walls it passes through): frictionless and elastic, so that a pipe laid closer to the
  /// floor than a grain's diameter rests on it instead of sinking through. 0: no pipe-wall contact.
  /// Not in the energy account (0 in a soil that tracks energy). Undamped: the pipe's Rayleigh
  /// damping must hold its ringing (tests/coupling/pipe_contacts.cpp, "a pipe on the floor wall").
  double wall_stiffness_npm = 0.0;
  /// How the pipe starts (coupling/pipe_start.hpp): its shape (6 per node, a pipe's
  /// displacements(); empty: straight; else at rest bent so, beam::Pipe::start_deflected) and its
  /// contacts' springs (by particle id and element; empty: from zero), as a bed left them.
  coupling::PipeStart start{};
};

/// \brief A coupled scene's energy account [J] (Simulator::energy(), a soil with dem::TrackEnergy).
/// The soil's and the pipe's accounts are each summed from their own forces' work, and the pipe
/// contacts' dissipation from the work of their dashpots and sliders on both sides (the grain's,
/// with the soil's kick weights; the pipe's, trapezoidal over its steps, as its load work). What
/// the pipe contacts were given and did not store or dissipate is the coupling's own error
/// (coupling_error_j(): mostly the pipe stepping every beam_every DEM steps and answering its loads
/// late; the bent centreline the contacts see matches the loads' Hermite shapes to first order in
/// the rotations). The account is exact at the end of a pipe step.
struct CoupledEnergy {
  dem::EnergyBudget soil;               ///< the grains; the pipe contacts' work on them is its external work
  beam::PipeEnergy pipe;                ///< the pipe; its load work includes the contacts' and its weight's
  double pipe_weight_work_j = 0;        ///< of the pipe's self-weight
  double pipe_contacts_stored_j = 0;    ///< in the pipe contacts' springs now
  double pipe_contacts_initial_j = 0;   ///< ... at prepare()
  double pipe_contacts_dashpot_j = 0;   ///< dissipated by the pipe contacts' dashpots (normal, tangential, rolling)
  double pipe_contacts_friction_j = 0;  ///< ... by their Coulomb sliders, and tangential springs dropped at separation
  double pipe_contacts_rolling_j = 0;   ///< ... by their rolling sliders, and rolling springs dropped at separation

  /// The work the grains and the pipe did on the pipe contacts.
  double pipe_contacts_work_j() const { return -(soil.external_work_j + pipe.load_work_j - pipe_weight_work_j); }
  double pipe_contacts_dissipated_j() const { return pipe_contacts_dashpot_j + pipe_contacts_friction_j + pipe_contacts_rolling_j; }
  /// What the pipe contacts' balance fails to close by: stored + dissipated - initial - work on them.
  double coupling_error_j() const {
    return pipe_contacts_stored_j - pipe_contacts_initial_j + pipe_contacts_dissipated_j() - pipe_contacts_work_j();
  }
  /// Work done on the scene from outside: moving walls, the pipe's supports, its weight.
  double work_in_j() const { return soil.wall_work_j + pipe.support_work_j + pipe_weight_work_j; }
  /// What the scene holds now: the grains' kinetic, elastic and potential energy, the pipe's kinetic
  /// energy and its internal forces' work (strain energy, and what plastic flow dissipated), the pipe
  /// contacts' springs.
  double stored_j() const {
    return soil.kinetic_j + soil.elastic_j + soil.potential_j + pipe.kinetic_j + pipe.internal_work_j + pipe_contacts_stored_j;
  }
  double initial_j() const { return soil.initial_j + pipe_contacts_initial_j; }
  double dissipated_j() const { return soil.dissipated_j() + pipe.damping_j + pipe_contacts_dissipated_j(); }
  /// The whole scene's: stored + dissipated - initial - work in, the soil's, the pipe's and the
  /// coupling's errors together.
  double balance_error_j() const { return soil.balance_error_j() + pipe.balance_error_j() + coupling_error_j(); }
};

namespace detail {
/// The pipe side of the pipe contacts' dissipation (an energy-tracking coupled scene): the
/// dissipative parts of the loads summed over the DEM steps of a pipe step, their averages of the
/// last pipe step, their work on the pipe, and the spring energy the sliders gave up.
struct PipeContactWork {
  Eigen::VectorXd dashpot_sum, slider_sum, rolling_sum, dashpot_last, slider_last, rolling_last, start_u;
  double dashpot_j = 0, slider_j = 0, rolling_j = 0, released_j = 0, rolling_released_j = 0;
  void resize(Eigen::Index n) {
    for (Eigen::VectorXd* v : {&dashpot_sum, &slider_sum, &rolling_sum, &dashpot_last, &slider_last, &rolling_last}) v->setZero(n);
  }
  template <class Archive>
  void state(Archive& ar) {
    ar(dashpot_sum, slider_sum, rolling_sum, dashpot_last, slider_last, rolling_last, dashpot_j, slider_j, rolling_j, released_j,
       rolling_released_j);
  }
};
struct no_contact_work {
  template <class Archive>
  void state(Archive&) {}
};
}  // namespace detail

template <class Soil, class PipeSlot, class GroundSlot>
class Simulator {
 public:
  static constexpr bool has_pipe = !is_none_v<PipeSlot>;
  static constexpr bool has_ground = !is_none_v<GroundSlot>;
  using Ground = std::conditional_t<has_ground, GroundSlot, ground::Still>;
  using Law = typename Soil::law_type;
  using Rolling = typename Soil::rolling_type;
  using Contacts = coupling::PipeContacts<Law, Rolling, std::conditional_t<Soil::tracks_energy, dem::TrackEnergy, none>>;
  using Setup = std::conditional_t<has_pipe, PipeSetup<PipeSlot, Law, Rolling>, none>;

  Soil soil;

  explicit Simulator(Soil s) : soil(std::move(s)) {}

  /// The pipe (has_pipe only): the model is taken with its ends held to the ground's end motion.
  void set_pipe(const Setup& setup)
    requires has_pipe
  {
    setup_ = setup;
  }
  /// \brief The ground movement and the container it drives: the box [lo, hi] cut into parts by
  /// the movement (`mask` selects the faces, by default all but the top).
  void set_ground(const Ground& g, const Vec3& lo_m, const Vec3& hi_m, unsigned mask = 0b011111)
    requires has_ground
  {
    ground_ = g;
    parts_ = g.container(lo_m, hi_m, mask);
    set_soil_box(lo_m, hi_m);
  }
  /// The soil's box, against which the pipe is checked (set_ground sets it too).
  void set_soil_box(const Vec3& lo_m, const Vec3& hi_m) { box_ = {lo_m, hi_m}; }

  /// Whether the ground movement goes by a ramp (ground/movement.hpp): a fault's offset, a
  /// landslide's movement or a pull.
  static constexpr bool ground_has_ramp =
      requires(Ground g) { g.offset; } || requires(Ground g) { g.movement; } || requires(Ground g) { g.pull; };
 private:
  /// The ground's ramp (ground_has_ramp), of a const ground or of one to change.
  template <class G>
  static auto& ramp_of(G& g)
    requires ground_has_ramp
  {
    if constexpr (requires { g.offset; }) return g.offset;
    else if constexpr (requires { g.movement; }) return g.movement;
    else return g.pull;
  }
  /// The ground's start time [s]: its ramp's, or a settlement's own.
  template <class G>
  static auto& start_of(G& g)
    requires(requires { ramp_of(g).start_s; } || requires { g.start_s; })
  {
    if constexpr (requires { ramp_of(g).start_s; }) return ramp_of(g).start_s;
    else return g.start_s;
  }
 public:
  /// Whether the ground movement has a start time that start_ground_at() can move (its ramp's or a
  /// settlement's start_s).
  static constexpr bool ground_has_start = requires(Ground g) { start_of(g); };
  /// When the ground movement starts [s] (ground_has_start).
  double ground_start_s() const
    requires ground_has_start
  {
    return start_of(ground_);
  }
  /// \brief Moves the ground movement's start to `start_s` [s]: a scene lies still, its soil
  /// bedding in around the pipe, until it is at rest (examples/common/bedding.hpp), and then lets
  /// the ground go. Allowed while the ground has not started (its start still ahead, or now), to a
  /// time no earlier than now; the pipe ends' prescribed motion follows. Checkpoints keep the start.
  void start_ground_at(double start_s)
    requires(has_ground && ground_has_start)
  {
    const double now = time_s();
    if (!(ground_start_s() >= now))
      throw input_error("ground start_s (to move)", ground_start_s(), ">= the present time " + std::to_string(now) + " s: the ground has already started");
    check::finite("ground start_s", start_s);
    if (!(start_s >= now)) throw input_error("ground start_s", start_s, ">= the present time " + std::to_string(now) + " s");
    start_of(ground_) = start_s;
    ground_.validate();
    if (prepared_) follow_ground_at_pipe_ends();
  }

  /// Validate and build everything (called by the first step).
  void prepare() {
    ground_.validate();
    if constexpr (has_ground) {
      first_wall_ = soil.walls.size();
      for (const auto& part : parts_) soil.walls.push_back(part.wall);
    }
    if constexpr (has_pipe) prepare_pipe();
    auto_step_ = soil.time_step.time_step_s == 0.0;
    soil.prepare([this](dem::ParticleSet& p) { add_pipe_forces(p); });
    if constexpr (has_pipe) {
      check_time_step();
      start_displacement_ = pipe_->displacements();
      contacts_initial_j_ = contacts_.stored_energy_j();
    }
    prepared_ = true;
  }

  /// \brief The energy account of the whole scene since prepare() (CoupledEnergy); the soil must
  /// track its energy (dem::TrackEnergy in its Energy slot).
  CoupledEnergy energy() const
    requires Soil::tracks_energy
  {
    CoupledEnergy e;
    e.soil = soil.energy();
    if constexpr (has_pipe) {
      e.pipe = pipe_->energy();
      e.pipe_weight_work_j = weight_.dot(pipe_->displacements() - start_displacement_);
      e.pipe_contacts_stored_j = contacts_.stored_energy_j();
      e.pipe_contacts_initial_j = contacts_initial_j_;
      const auto& w = contact_work_;
      e.pipe_contacts_dashpot_j = -(e.soil.external_dashpot_work_j + w.dashpot_j);
      e.pipe_contacts_friction_j = -(e.soil.external_slider_work_j + w.slider_j) + w.released_j;
      e.pipe_contacts_rolling_j = -(e.soil.external_rolling_work_j + w.rolling_j) + w.rolling_released_j;
    }
    return e;
  }

  void step() {
    if (!prepared_) prepare();
    if constexpr (has_ground) {
      // the parts move while the ground does
      const bool moving = any_rate(soil.time_s());
      for (std::size_t k = 0; k < parts_.size(); ++k) soil.walls[first_wall_ + k].velocity_mps = moving ? parts_[k].velocity_mps : Vec3::Zero();
    }
    soil.step([this](dem::ParticleSet& p) { add_pipe_forces(p); });
    if constexpr (has_pipe) {
      load_sum_ += node_load_;
      if constexpr (Soil::tracks_energy) {
        const auto& parts = contacts_.energy_parts();
        contact_work_.dashpot_sum += parts.dashpot_load;
        contact_work_.slider_sum += parts.slider_load;
        contact_work_.rolling_sum += parts.rolling_load;
        contact_work_.released_j += parts.released_j;
        contact_work_.rolling_released_j += parts.rolling_released_j;
      }
      if (++since_beam_ == beam_every_) advance_pipe();
    }
  }

  /// Steps until simulated time `end_s`, calling observer(*this) every `every` steps; with
  /// `progress`, a progress line (step, time, ground movement, ETA, particle-steps per second).
  /// A run that goes unstable stops with instability_error; if its state is still finite (a
  /// particle caught outrunning its contacts, a step the stiffening contacts made unstable), the
  /// observer sees that last state first, so that what it writes ends there. After
  /// io::install_stop_handlers(), SIGINT or SIGTERM ends the run at the end of a step: stopped()
  /// is then true, and the caller writes a checkpoint and its outputs.
  void run_until(double end_s, const std::function<void(const Simulator&)>& observer = {}, std::size_t every = 1,
                 bool progress = false) {
    if (!prepared_) prepare();
    const auto first = soil.step_count();
    const auto total = static_cast<std::size_t>(std::max(0.0, std::ceil((end_s - soil.time_s()) / soil.dt_s())));
    std::optional<io::Progress> line;
    if (progress) line.emplace(total, soil.particles.size());
    while (soil.time_s() < end_s - 0.5 * soil.dt_s()) {
      if (io::stop_signal() != 0) {
        stopped_ = true;
        break;
      }
      try {
        step();
      } catch (const instability_error&) {
        if (observer && state_is_finite()) observer(*this);
        throw;
      }
      if (observer && soil.step_count() % every == 0) observer(*this);
      if (line) {
        char extra[64];
        std::snprintf(extra, sizeof extra, "ground %.4g m", ground_amount_m());
        line->update(soil.step_count() - first, soil.time_s(), extra);
      }
    }
    if (line) line->update(soil.step_count() - first, soil.time_s(), stopped_ ? "stopped" : "done", true);
  }
  /// Whether run_until() returned early because a stop signal arrived.
  bool stopped() const { return stopped_; }

  double time_s() const { return soil.time_s(); }
  /// Particles (positions, velocities) and pipe (displacements) all finite.
  bool state_is_finite() const {
    if (!soil.particles.position_m.allFinite() || !soil.particles.velocity_mps.allFinite()) return false;
    if constexpr (has_pipe)
      if (pipe_ && !pipe_->displacements().allFinite()) return false;
    return true;
  }
  const Ground& ground() const { return ground_; }
  /// The relative offset (or movement) of the ground at the current time [m].
  double ground_amount_m() const {
    if constexpr (ground_has_ramp) return ramp_of(ground_).amount_m(time_s());
    else if constexpr (requires { ground_.amount_m(0.0); }) return ground_.amount_m(time_s());
    else return 0.0;
  }
  const PipeSlot& pipe() const
    requires has_pipe
  {
    return *pipe_;
  }
  const Contacts& pipe_contacts() const
    requires has_pipe
  {
    return contacts_;
  }
  const coupling::PipeState& pipe_state() const
    requires has_pipe
  {
    return state_;
  }
  /// Loads of the particles on the pipe nodes at the last step (6 per node: forces [N], moments [N m]).
  const Eigen::VectorXd& pipe_loads() const
    requires has_pipe
  {
    return node_load_;
  }
  int beam_every() const { return beam_every_; }
  /// The pipe-contact stable step estimate [s] (has_pipe), infinity otherwise.
  double pipe_contact_time_step_limit_s() const { return pipe_limit_s_; }

  /// \brief Writes the whole state that evolves (soil with its contact histories, pipe with its
  /// plastic history, pipe contacts, the loads summed towards the next pipe step, time and step
  /// counters; the ground movement follows from the time) to `path`, under a temporary name renamed
  /// when complete. A scene built by the same code and given to load_checkpoint() continues the run
  /// bit for bit.
  /// An observer may call it (it only reads), for checkpoints at chosen intervals. `extra(writer)`
  /// appends what else the run needs to go on as it would have (an observer's peaks, its series so
  /// far), read back by the same callable given to load_checkpoint. `kind` is the file's first line
  /// (a program that checkpoints more than one phase can name each).
  static constexpr const char* checkpoint_kind = "pipedem-checkpoint 2";  // 2: the ground's start
  template <class Extra>
  void save_checkpoint(const std::filesystem::path& path, Extra&& extra, const std::string& kind = checkpoint_kind) const {
    if (!prepared_) throw input_error("checkpoint", path.string(), "a prepared simulator (call prepare() or step() first)");
    io::write_checkpoint(path, kind, checkpoint_signature(), [&](io::StateWriter& w) {
      const_cast<Simulator*>(this)->state(w);  // state() lists the members for both directions; the writer only reads them
      extra(w);
    });
  }
  void save_checkpoint(const std::filesystem::path& path) const {
    save_checkpoint(path, [](io::StateWriter&) {});
  }
  /// \brief Reads a checkpoint of save_checkpoint() into this simulator, which must be built from the
  /// same scene (the same composed type; the laws and settings come from the code), and then what
  /// `extra(reader)` reads (the same list save_checkpoint's `extra` wrote). Throws input_error naming
  /// the file on a file of another type or kind or a short or damaged file.
  template <class Extra>
  void load_checkpoint(const std::filesystem::path& path, Extra&& extra, const std::string& kind = checkpoint_kind) {
    if (!prepared_) prepare();
    io::read_checkpoint(path, kind, checkpoint_signature(), [&](io::StateReader& r) {
      state(r);
      extra(r);
    });
    follow_ground_at_pipe_ends();  // the start read may differ from the scene's as built
  }
  void load_checkpoint(const std::filesystem::path& path) {
    load_checkpoint(path, [](io::StateReader&) {});
  }

 private:
  static std::string checkpoint_signature() { return typeid(Simulator).name(); }

  template <class Archive>
  void state(Archive& ar) {
    ar(soil, beam_every_, since_beam_, pipe_limit_s_, node_load_, load_sum_, weight_, reference_, soil_rebuilds_, start_displacement_,
       contacts_initial_j_, contact_work_);
    if constexpr (has_pipe) ar(*pipe_, contacts_, state_);
    if constexpr (ground_has_start) ar(start_of(ground_));
  }

  /// The pipe ends' prescribed motion from the ground as it now is (its start may have moved).
  void follow_ground_at_pipe_ends() {
    if constexpr (has_pipe && ground_has_start) pipe_->set_prescribed_histories(hold_pipe_ends(setup_->model, ground_, setup_->ends).prescribed);
  }

  void prepare_pipe() {
    if constexpr (has_pipe) {
      if (!setup_) throw input_error("pipe", "not set", "set_pipe(...) before the first step (or none in the Pipe slot)");
      auto& s = *setup_;
      s.model.validate();
      check::non_negative("pipe.wall_stiffness_npm", s.wall_stiffness_npm);
      if (Soil::tracks_energy && s.wall_stiffness_npm > 0.0)
        throw input_error("pipe.wall_stiffness_npm", s.wall_stiffness_npm, "0 in a soil that tracks energy (the pipe-wall springs are not in its account)");
      check_pipe_inside_particles(s.model);
      beam::Model held = hold_pipe_ends(s.model, ground_, s.ends);
      pipe_.emplace(held, s.material, s.solver, soil.time_s());  // a soil after its pour has its clock running
      if (s.start.displacements.size() > 0) pipe_->start_deflected(s.start.displacements);
      contacts_.law = s.surface_law;
      contacts_.rolling = s.surface_rolling;
      contacts_.prepare();
      contacts_.set_elements(s.model.elements.size());
      if (!s.start.contact_springs.empty()) contacts_.adopt_springs(s.start.contact_springs, s.model.elements.size());
      state_.elements = s.model.elements;
      state_.end_tangent.assign(s.model.elements.size(), {Vec3::Zero(), Vec3::Zero()});
      state_.radius_m = 0.5 * s.model.section.outer_diameter_m;
      node_end_.assign(static_cast<std::size_t>(s.model.nodes()), {0, 0});  // each node's first element end
      for (std::size_t e = s.model.elements.size(); e-- > 0;)
        for (std::size_t end = 2; end-- > 0;) node_end_[static_cast<std::size_t>(s.model.elements[e][end])] = {e, end};
      const auto n = static_cast<Eigen::Index>(s.model.nodes());
      state_.node_position_m = s.model.nodes_m;
      state_.node_velocity_mps = state_.node_spin_radps = Mat3X::Zero(3, n);
      node_load_ = load_sum_ = Eigen::VectorXd::Zero(6 * n);
      if constexpr (Soil::tracks_energy) contact_work_.resize(6 * n);
      weight_ = Eigen::VectorXd::Zero(6 * n);
      if (s.self_weight)
        for (std::size_t e = 0; e < s.model.elements.size(); ++e) {
          const double w = s.model.material.density_kgm3 * s.model.section.area_m2() * s.model.element_length_m(s.model.elements[e]);
          for (const auto node : s.model.elements[e]) weight_.segment<3>(6 * static_cast<Eigen::Index>(node)) += 0.5 * w * soil.gravity_mps2;
        }
    }
  }

  /// The pipe must lie in the soil's box (when one is set): every node inside it, within D/2.
  void check_pipe_inside_particles(const beam::Model& m) const {
    if (!box_) return;
    const auto& [lo, hi] = *box_;
    for (index_t k = 0; k < m.nodes(); ++k)
      for (int c = 0; c < 3; ++c) {
        const double x = m.nodes_m(c, k), pad = 0.5 * m.section.outer_diameter_m;
        if (x < lo[c] - pad || x > hi[c] + pad)
          throw input_error("pipe node " + std::to_string(k) + " coordinate " + std::to_string(c), x,
                            "inside the soil [" + std::to_string(lo[c] - pad) + ", " + std::to_string(hi[c] + pad) + "] m");
      }
  }

  void check_time_step() {
    if constexpr (has_pipe) {
      auto& s = *setup_;
      const auto& p = soil.particles;
      double rmean = 0.0;
      for (index_t i = 0; i < p.size(); ++i) rmean += p.radius_m[i];
      rmean = p.size() ? rmean / static_cast<double>(p.size()) : state_.radius_m;
      // contacts a particle can have with the pipe: at most a few (it is convex); per node: the
      // element surface around the node over the area of a grain's footprint
      pipe_limit_s_ = contacts_.time_step_limit_s(p, state_.radius_m, 2.0);
      // a step the soil chose for itself is cut to the same fraction of the pipe contacts' limit
      if (auto_step_) soil.time_step.time_step_s = std::min(soil.time_step.time_step_s, soil.time_step.recommended_fraction * pipe_limit_s_);
      if (soil.time_step.time_step_s > pipe_limit_s_ && !soil.time_step.force) {
        std::ostringstream m;
        m << "<= " << pipe_limit_s_ << " s, the stable limit of the particle-pipe contacts";
        throw input_error("time_step.time_step_s", soil.time_step.time_step_s, m.str());
      }
      const double dt = soil.time_step.time_step_s;
      const double l = s.model.element_length_m(s.model.elements.front());
      const double per_node = s.assumed_contacts_per_node > 0.0 ? s.assumed_contacts_per_node
                                                               : pi * 2.0 * state_.radius_m * l / (pi * rmean * rmean);
      const contact::Coefficients k = contacts_.law.time_step_coefficients(rmean, state_.radius_m, 1.0 / (p.size() ? p.mass_kg.mean() : 1.0), 0.0);
      const double node_mass = s.model.material.density_kgm3 * s.model.section.area_m2() * l;
      // the pipe sees its loads a beam step late, which feeds energy in at first order in that
      // step: keep it below a fiftieth of the period of a node on its contact springs (a tenth
      // cost 1.2 % of the energy through paper 001's soft pipe and 1.8 % of its strike-slip
      // scene's peak strains, a fiftieth 0.24 % and 0.1 %, for 4 % more time in reverse_fault:
      // docs/stability.md, docs/accuracy.md)
      const double contact_period = 2.0 * pi * std::sqrt(node_mass / (per_node * k.kn_tangent));
      int every = s.beam_every;
      if (every <= 0) every = std::clamp(static_cast<int>(0.02 * contact_period / dt), 1, 1000);
      if constexpr (!PipeSlot::solver_type::implicit) {
        const double stable = pipe_->stable_step_s();
        every = std::min(every, std::max(1, static_cast<int>(stable / dt)));
        if (every * dt > stable)
          throw input_error("time_step.time_step_s", dt, "<= the pipe's explicit stable step " + std::to_string(stable) + " s");
      }
      beam_every_ = every;
    }
  }

  /// Whether the ground movement is under way at t (its ramp's rate is non-zero).
  bool any_rate(double t) const {
    if constexpr (ground_has_ramp) return ramp_of(ground_).rate_mps(t) > 0.0;
    else if constexpr (requires { ground_.sinking(t); }) return ground_.sinking(t);
    else return false;
  }

  void add_pipe_forces(dem::ParticleSet& p) {
    if constexpr (has_pipe) {
      // the pipe where it will be at the force time (its last state moved on by its velocity)
      const double ahead = soil.time_s() - pipe_->time_s();
      const Eigen::VectorXd& u = pipe_->displacements();
      const Eigen::VectorXd& v = pipe_->velocities();
      const beam::Model& m = pipe_->model();
      for (index_t k = 0; k < m.nodes(); ++k) {
        const auto d = static_cast<Eigen::Index>(6 * k);
        state_.node_velocity_mps.col(k) = v.segment<3>(d);
        state_.node_spin_radps.col(k) = v.segment<3>(d + 3);
        state_.node_position_m.col(k) = m.nodes_m.col(k) + u.segment<3>(d) + ahead * v.segment<3>(d);
      }
      // each element's end tangents: its initial direction turned by the nodal rotation (small
      // rotations: linear in them, as the Hermite shapes are), moved on by the spin as the nodes are
      for (std::size_t e = 0; e < m.elements.size(); ++e)
        for (std::size_t end = 0; end < 2; ++end) {
          const index_t k = m.elements[e][end];
          const Vec3 e0 = (m.nodes_m.col(m.elements[e][1]) - m.nodes_m.col(m.elements[e][0])).normalized();
          const Vec3 w = v.segment<3>(static_cast<Eigen::Index>(6 * k + 3));
          Vec3 t;
          if constexpr (PipeSlot::kinematics_type::finite_rotations) t = pipe_->node_rotation(k) * e0;
          else t = e0 + Vec3(u.segment<3>(static_cast<Eigen::Index>(6 * k + 3))).cross(e0);
          state_.end_tangent[e][end] = t + ahead * w.cross(t);
        }
      double moved = std::numeric_limits<double>::infinity();
      if (reference_.cols() == state_.node_position_m.cols()) moved = (state_.node_position_m - reference_).colwise().norm().maxCoeff();
      if (soil.rebuild_count() != soil_rebuilds_ || moved > 0.5 * soil.search.skin_m()) {
        contacts_.rebuild(p, state_, soil.search.skin_m());
        soil_rebuilds_ = soil.rebuild_count();
        reference_ = state_.node_position_m;
      }
      if constexpr (Soil::tracks_energy) contacts_.add_forces(p, state_, soil.dt_s(), node_load_, &soil.external_force_parts());
      else contacts_.add_forces(p, state_, soil.dt_s(), node_load_);
      if (setup_->wall_stiffness_npm > 0.0) add_wall_loads(setup_->wall_stiffness_npm);
    }
  }

  /// Each node against the walls that run along its element: a frictionless spring k overlap
  /// along the wall's normal, the pipe's outer radius the node's reach.
  void add_wall_loads(double k) {
    for (std::size_t node = 0; node < node_end_.size(); ++node) {
      const auto [e, end] = node_end_[node];
      const auto col = static_cast<Eigen::Index>(node);
      const Vec3 t = state_.end_tangent[e][end].normalized();
      const Vec3 x = state_.node_position_m.col(col);
      for (const auto& w : soil.walls) {
        if (std::abs(w.normal.dot(t)) > 0.5) continue;  // the pipe passes through this wall
        const auto touch = w.touch(x, state_.radius_m);
        if (touch.overlap_m > 0.0) node_load_.segment<3>(6 * col) += k * touch.overlap_m * touch.normal;
      }
    }
  }

  void advance_pipe() {
    if constexpr (has_pipe) {
      const Eigen::VectorXd f = load_sum_ / static_cast<double>(since_beam_) + weight_;
      if constexpr (Soil::tracks_energy) contact_work_.start_u = pipe_->displacements();
      pipe_->advance(since_beam_ * soil.dt_s(), f);
      if constexpr (Soil::tracks_energy) book_contact_work();
      load_sum_.setZero();
      since_beam_ = 0;
    }
  }

  /// The pipe-side work of the pipe contacts' dissipative loads over the pipe step just taken, with
  /// the rule the pipe sums its load work by (trapezoidal for an implicit solver, the step's load
  /// for an explicit one).
  void book_contact_work() {
    if constexpr (has_pipe && Soil::tracks_energy) {
      auto& w = contact_work_;
      w.start_u = pipe_->displacements() - w.start_u;
      const double n = static_cast<double>(since_beam_);
      auto book = [&](Eigen::VectorXd& sum, Eigen::VectorXd& last, double& work) {
        sum /= n;
        if constexpr (PipeSlot::solver_type::implicit) work += 0.5 * (last + sum).dot(w.start_u);
        else work += sum.dot(w.start_u);
        last.swap(sum);
        sum.setZero();
      };
      book(w.dashpot_sum, w.dashpot_last, w.dashpot_j);
      book(w.slider_sum, w.slider_last, w.slider_j);
      book(w.rolling_sum, w.rolling_last, w.rolling_j);
    }
  }

  [[no_unique_address]] Ground ground_{};
  std::vector<ground::ContainerPart> parts_;
  std::optional<std::pair<Vec3, Vec3>> box_;
  std::size_t first_wall_ = 0;
  bool prepared_ = false;
  bool auto_step_ = false;
  bool stopped_ = false;
  int beam_every_ = 1, since_beam_ = 0;
  double pipe_limit_s_ = std::numeric_limits<double>::infinity();
  // pipe: empty when has_pipe is false
  std::optional<std::conditional_t<has_pipe, Setup, int>> setup_;
  /// an element end at each node (its tangent)
  [[no_unique_address]] std::conditional_t<has_pipe, std::vector<std::pair<std::size_t, std::size_t>>, none> node_end_{};
  std::optional<std::conditional_t<has_pipe, PipeSlot, int>> pipe_;
  [[no_unique_address]] std::conditional_t<has_pipe, Contacts, none> contacts_{};
  [[no_unique_address]] std::conditional_t<has_pipe, coupling::PipeState, none> state_{};
  Eigen::VectorXd node_load_, load_sum_, weight_, start_displacement_;
  double contacts_initial_j_ = 0.0;
  [[no_unique_address]] std::conditional_t<has_pipe && Soil::tracks_energy, detail::PipeContactWork, detail::no_contact_work> contact_work_{};
  Mat3X reference_;
  std::size_t soil_rebuilds_ = ~std::size_t{0};
};

}  // namespace pipedem
