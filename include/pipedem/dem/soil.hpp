#pragma once
/// \file
/// \brief The DEM soil: particles, walls and contacts composed at compile time from policies.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "pipedem/contact/concepts.hpp"
#include "pipedem/contact/contact_list.hpp"
#include "pipedem/contact/frictional_force.hpp"
#include "pipedem/contact/rolling_resistance.hpp"
#include "pipedem/core/conventions.hpp"
#include "pipedem/core/errors.hpp"
#include "pipedem/core/none.hpp"
#include "pipedem/dem/contact_springs.hpp"
#include "pipedem/dem/energy_budget.hpp"
#include "pipedem/dem/particle_set.hpp"
#include "pipedem/integrate/concepts.hpp"
#include "pipedem/integrate/critical_time_step.hpp"
#include "pipedem/integrate/velocity_verlet.hpp"
#include "pipedem/search/concepts.hpp"
#include "pipedem/search/verlet_cells.hpp"
#include "pipedem/walls/wall.hpp"

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace pipedem::dem {

namespace detail {
/// An empty history per slot: two empty members of one type could not share an address.
template <int Slot>
struct no_history {};
template <class P, int Slot>
struct history_of {
  using type = typename P::history_type;
};
template <int Slot>
struct history_of<none, Slot> {
  using type = no_history<Slot>;
};

/// What an energy-tracking contact remembers: its shear springs' energy, released if it separates,
/// and what their sliders' account keeps of the last evaluation (contact::SliderMemory).
struct ShearEnergy {
  double tangential_j = 0.0, rolling_j = 0.0;
  contact::SliderMemory tangential, rolling;
};

/// What the energy account keeps of one kind of contact (particle pairs, or particle-wall pairs)
/// per evaluation: the non-conservative parts of the forces on body i and of the torques (pairs: 2 q
/// on i, 2 q + 1 on j; walls: q), the springs' energy, what the sliders' springs gave up.
struct ContactEnergy {
  Mat3X dashpot_n, dashpot_nm, slider_n, slider_nm, rolling_slider_nm;
  VecX stored_j, released_j, rolling_released_j;
  void resize(Eigen::Index contacts, Eigen::Index torque_columns, bool rolling) {
    dashpot_n.resize(3, contacts);
    slider_n.resize(3, contacts);
    for (Mat3X* m : {&dashpot_nm, &slider_nm}) m->resize(3, torque_columns);
    if (rolling) rolling_slider_nm.resize(3, torque_columns);
    for (VecX* v : {&stored_j, &released_j, &rolling_released_j}) v->resize(contacts);
  }
};

/// The work space of an energy-tracking soil (an empty member otherwise).
struct EnergyScratch {
  ContactEnergy pairs, walls;
  // per particle: the dashpot, slider, rolling slider, external (add_forces) and integrator-removed
  // forces and torques of the last evaluation, whose work is still being summed; the velocities
  // before the closing kick
  Mat3X dashpot_n, dashpot_nm, slider_n, slider_nm, rolling_slider_nm, external_n, external_nm, removed_n, removed_nm,
      half_velocity_mps, half_spin_radps;
  ExternalForceParts external_parts;  // of external_n and external_nm, what add_forces says is dissipative
  bool external_parts_used = false;   // add_forces asked for external_parts (a pipe): zero and book them
  Eigen::Matrix<double, 8, Eigen::Dynamic> block_sums;  // partial sums over fixed blocks of particles
  EnergyBudget sums;  // the dissipated, work-in, initial and elastic parts; kinetic and potential are computed on demand

  template <class Archive>
  void state(Archive& ar) {
    ar(dashpot_n, dashpot_nm, slider_n, slider_nm, rolling_slider_nm, external_n, external_nm, removed_n, removed_nm, sums.dashpot_j,
       sums.friction_j, sums.rolling_j, sums.damping_j, sums.wall_work_j, sums.external_work_j, sums.initial_j, sums.elastic_j,
       external_parts, external_parts_used, sums.external_dashpot_work_j, sums.external_slider_work_j, sums.external_rolling_work_j);
  }
};
template <bool Track>
struct energy_of {
  using type = no_history<2>;
  using scratch = no_history<3>;
};
template <>
struct energy_of<true> {
  using type = ShearEnergy;
  using scratch = EnergyScratch;
};
}  // namespace detail

/// \brief How the time step is chosen and checked (REFERENCES.md, "Time steps").
struct TimeStepSettings {
  double time_step_s = 0.0;               ///< the step [s]; 0 = recommended_fraction * the estimate
  double assumed_contacts = 6.0;          ///< contacts per particle assumed at set-up
  double recommended_fraction = 0.2;      ///< a step above this fraction of the limit draws a warning
  bool force = false;                     ///< run a step above the estimated limit anyway
  bool recheck_at_rebuild = true;         ///< re-check against the actual contacts at each rebuild
  /// A particle that moves more than this fraction of its radius in one step has outrun its contacts
  /// (they resolve an overlap over many steps): the run stops with instability_error while the state
  /// is still finite, so that observers can write it. Infinity: never.
  double runaway_fraction = 0.5;
};

/// \brief DEM soil composed from policies; `pipedem::none` in the Rolling, Cohesion or Periodic
/// slot removes that physics at compile time; dem::TrackEnergy in the Energy slot adds the energy
/// balance (energy()).
///
/// Set the public members, add particles and walls, then call step() or run(): the first step
/// validates everything (input_error names the field) and builds the contact list.
/// One step: kick-drift with the rebuild check in one pass, rebuild if some particle moved more
/// than half the skin, pair forces added to their particles by the thread that owns them, in a
/// fixed order, with gravity and (when nothing else adds forces) the closing kick of each particle
/// as soon as its sum is complete.
template <contact::ContactLaw Law, class Rolling = none, integrate::Integrator Integrator = integrate::VelocityVerlet,
          search::ContactSearch Search = search::VerletCells, class Cohesion = none, class Periodic = none,
          class Energy = none>
  requires contact::RollingResistance<Rolling> && contact::Cohesion<Cohesion> &&
           (is_none_v<Energy> || std::same_as<Energy, TrackEnergy>)
class Soil {
 public:
  static constexpr bool has_rolling = !is_none_v<Rolling>;
  static constexpr bool has_cohesion = !is_none_v<Cohesion>;
  static constexpr bool has_periodic = !is_none_v<Periodic>;
  static constexpr bool tracks_energy = !is_none_v<Energy>;
  static_assert(!(tracks_energy && has_cohesion), "TrackEnergy does not yet account a bond's energy: use it without Cohesion");
  /// Whether the integrator may change the forces before the closing kick (local damping does;
  /// plain velocity Verlet does not, and the energy account then skips looking).
  static constexpr bool integrator_changes_forces = !std::is_same_v<Integrator, integrate::VelocityVerlet>;
  using law_type = Law;
  using rolling_type = Rolling;
  using integrator_type = Integrator;
  using search_type = Search;
  using cohesion_type = Cohesion;
  using periodic_type = Periodic;

  /// Everything one contact remembers from step to step.
  struct History {
    Vec3 spring_m = Vec3::Zero();  ///< tangential spring elongation
    [[no_unique_address]] typename detail::history_of<Rolling, 0>::type rolling{};
    [[no_unique_address]] typename detail::history_of<Cohesion, 1>::type bond{};
    [[no_unique_address]] typename detail::energy_of<tracks_energy>::type energy{};
  };
  using contact_list_type = contact::ContactList<History>;

  ParticleSet particles;
  std::vector<walls::Wall> walls;
  Law law{};                        ///< particle-particle
  std::optional<Law> wall_law;      ///< particle-wall; the particle law if unset
  [[no_unique_address]] Rolling rolling{};
  [[no_unique_address]] Cohesion cohesion{};
  [[no_unique_address]] Integrator integrator{};
  Search search{};
  [[no_unique_address]] Periodic periodic{};
  Vec3 gravity_mps2 = conventions::gravity();
  TimeStepSettings time_step{};
  /// Reorder the particles by cell at each rebuild (cell-grid searches), so that neighbours are
  /// near in memory. Indices then change; ids do not: find a particle with index_of(id).
  bool reorder_by_cell = true;
  /// Keep each wall contact's force for wall_load_n (always kept when the soil tracks energy).
  /// Off by default: kept always, the stores cost the settle bench 1.5 % (0.23 wall pairs per grain).
  bool keep_wall_loads = false;
  /// Where warnings go (a step above the recommended fraction of the limit, ...).
  std::function<void(const std::string&)> warn = [](const std::string& s) { std::cerr << "pipedem: warning: " << s << '\n'; };

  /// \brief Validate the scene, estimate the stable step, build the contacts and evaluate the
  /// first forces. Called by the first step(); call it yourself to see errors early.
  void prepare() {
    prepare([](ParticleSet&) {});
  }
  /// The same with `add_forces(particles)` called after the contact forces, as in step(add_forces).
  template <class AddForces>
  void prepare(AddForces&& add_forces) {
    static_assert(contact::check_contact_law<Law>());
    static_assert(contact::check_rolling_resistance<Rolling>());
    static_assert(contact::check_cohesion<Cohesion>());
    static_assert(integrate::check_integrator<Integrator>());
    static_assert(search::check_contact_search<Search>());
    law.prepare();
    if (!wall_law) wall_law = law;
    wall_law->prepare();
    if constexpr (has_rolling) rolling.prepare();
    if constexpr (has_cohesion) cohesion.prepare();
    if constexpr (requires { integrator.validate(); }) integrator.validate();
    if constexpr (has_periodic) periodic.validate();
    for (int k = 0; k < 3; ++k) check::finite("gravity_mps2", gravity_mps2[k]);
    for (const auto& w : walls) w.validate();
    if constexpr (has_periodic) {
      // a wall whose plane contains the periodic axis runs on without end along it: a part that
      // moves along the axis (paper 001's basement halves) would otherwise open a gap at the
      // periodic faces through which grains fall
      Vec3 e = Vec3::Zero();
      e[Periodic::axis] = 1.0;
      for (auto& w : walls) {
        if (std::abs(w.u_axis.dot(e)) > 0.999) w.half_u_m = std::numeric_limits<double>::infinity();
        if (std::abs(w.v_axis.dot(e)) > 0.999) w.half_v_m = std::numeric_limits<double>::infinity();
      }
    }
    check_particles();
    if constexpr (requires { search.choose_skin(1.0); }) search.choose_skin(particles.max_radius());
    check::non_negative("search.skin_m", search.skin_m());
    if constexpr (has_periodic) {
      const double need = 2.0 * (2.0 * particles.max_radius() + search.skin_m());
      if (!(periodic.length_m() > need))
        throw input_error("periodic length (hi_m - lo_m)", periodic.length_m(),
                          "> 2 (2 r_max + skin) = " + std::to_string(need) + " m");
    }
    check::positive("time_step.assumed_contacts", time_step.assumed_contacts);
    check::in_range("time_step.recommended_fraction", time_step.recommended_fraction, 1e-6, 1.0, "(0, 1]");
    if (!(time_step.runaway_fraction > 0.0))
      throw input_error("time_step.runaway_fraction", time_step.runaway_fraction, "> 0 (infinity: never stop for it)");
    setup_limit_s_ = setup_time_step_limit();
    if (time_step.time_step_s == 0.0) time_step.time_step_s = time_step.recommended_fraction * setup_limit_s_;
    check::positive("time_step.time_step_s", time_step.time_step_s);
    if (time_step.time_step_s > setup_limit_s_ && !time_step.force) {
      std::ostringstream s;
      s << "<= " << setup_limit_s_ << " s, the stable limit estimated for " << time_step.assumed_contacts
        << " contacts per particle (set time_step.force to run anyway)";
      throw input_error("time_step.time_step_s", time_step.time_step_s, s.str());
    }
    if (time_step.time_step_s > time_step.recommended_fraction * setup_limit_s_) {
      std::ostringstream s;
      s << "time step " << time_step.time_step_s << " s is " << time_step.time_step_s / setup_limit_s_
        << " of the estimated stable limit " << setup_limit_s_ << " s (recommended at most "
        << time_step.recommended_fraction << ")";
      warn(s.str());
    }
    inv_mass_ = particles.mass_kg.cwiseInverse();
    wall_reference_.assign(walls.size(), Vec3::Zero());
    prepared_size_ = particles.size();
    prepared_ = true;
    if (!adopted_walls_.empty()) adopt_wall_contacts();
    rebuild();
    if constexpr (tracks_energy) energy_.sums = EnergyBudget{};
    compute_forces<false>(0.5 * time_step.time_step_s);  // the first forces act in one half kick only
    if constexpr (tracks_energy) energy_before_external();
    add_forces(particles);
    if constexpr (tracks_energy) {
      energy_after_external();
      energy_.removed_n.setZero(3, static_cast<Eigen::Index>(particles.size()));
      energy_.removed_nm.setZero(3, static_cast<Eigen::Index>(particles.size()));
      // the v^0 part of the first opening kick, as after a closing one
      energy_kick_work(0.25 * time_step.time_step_s, [&](Eigen::Index i) {
        return std::pair<Vec3, Vec3>(particles.velocity_mps.col(i), particles.spin_radps.col(i));
      });
      energy_.sums.initial_j = particles.kinetic_energy_j() + energy_.sums.elastic_j + potential_energy_j();
    }
  }

  /// The add_forces of a step without other bodies: the closing kick then joins the gather.
  struct NoExternalForces {
    void operator()(ParticleSet&) const {}
  };

  /// \brief Advance one step.
  void step() { step(NoExternalForces{}); }
  /// \brief Advance one step; `add_forces(particles)` adds forces of other bodies (a pipe) to
  /// force_n and torque_nm after the soil's own gather and before the closing half of the integrator.
  template <class AddForces>
  void step(AddForces&& add_forces) {
    if (!prepared_ || particles.size() != prepared_size_) prepare(add_forces);
    const double dt = time_step.time_step_s;
    for (std::size_t w = 0; w < walls.size(); ++w) {
      walls[w].point_m += dt * walls[w].velocity_mps;
      wall_travel_m_ = std::max(wall_travel_m_, (walls[w].point_m - wall_reference_[w]).norm());
    }
    ++steps_;
    time_s_ += dt;
    const bool rebuild_now = open_step(dt);
    // the last evaluation's forces did their opening half kick v^n -> v^{n+1/2}: work F . (v^n + v^{n+1/2}) dt / 4,
    // whose v^n part the closing kick added already
    if constexpr (tracks_energy) energy_kick_work(0.25 * dt, [&](Eigen::Index i) {
      return std::pair<Vec3, Vec3>(particles.velocity_mps.col(i), particles.spin_radps.col(i));
    });
    if (rebuild_now) rebuild();
    constexpr bool close_in_gather = !tracks_energy && std::is_same_v<std::remove_cvref_t<AddForces>, NoExternalForces>;
    compute_forces<close_in_gather>(dt);
    if constexpr (close_in_gather) return;
    if constexpr (tracks_energy) energy_before_external();
    add_forces(particles);
    if constexpr (tracks_energy) {
      energy_after_external();
      if constexpr (integrator_changes_forces) {
        energy_.removed_n = particles.force_n;  // what the integrator changes (local damping)
        energy_.removed_nm = particles.torque_nm;
      }
      energy_.half_velocity_mps = particles.velocity_mps;
      energy_.half_spin_radps = particles.spin_radps;
    }
    close_step(dt);
    if constexpr (tracks_energy) {
      if constexpr (integrator_changes_forces) {
        energy_.removed_n -= particles.force_n;
        energy_.removed_nm -= particles.torque_nm;
      }
      // the closing half kick v^{n-1/2} -> v^n, and the v^n part of the opening one to come (energy()
      // takes that part out again until the kick is done)
      energy_kick_work(0.25 * dt, [&](Eigen::Index i) {
        return std::pair<Vec3, Vec3>(energy_.half_velocity_mps.col(i) + 2.0 * particles.velocity_mps.col(i),
                                     energy_.half_spin_radps.col(i) + 2.0 * particles.spin_radps.col(i));
      });
    }
  }

  /// \brief The energy account now (docs/dem.md, "Energy balance"): stored energies computed from
  /// the current state, dissipation and work summed step by step since prepare().
  EnergyBudget energy() const
    requires tracks_energy
  {
    EnergyBudget e = energy_.sums;
    // the opening kick of the last forces has not happened yet: take out its v^n part
    const double quarter = 0.25 * time_step.time_step_s;
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(particles.size()); ++i)
      energy_book(e, -quarter, energy_.external_parts_used ? energy_powers<true>(i, particles.velocity_mps.col(i), particles.spin_radps.col(i))
                                                    : energy_powers<false>(i, particles.velocity_mps.col(i), particles.spin_radps.col(i)));
    e.kinetic_j = particles.kinetic_energy_j();
    e.elastic_j = energy_.sums.elastic_j;
    e.potential_j = potential_energy_j();
    return e;
  }

  /// \brief Where add_forces puts the dissipative parts of the forces it adds (zeroed before each
  /// add_forces), so that energy() books their work on the particles (external_*_work_j).
  ExternalForceParts& external_force_parts()
    requires tracks_energy
  {
    if (!energy_.external_parts_used) {  // from now on they are zeroed before, and booked after, each add_forces
      energy_.external_parts_used = true;
      zero_external_parts();
    }
    return energy_.external_parts;
  }

  /// Gravitational energy -sum m g . x [J], zero with every particle at the origin.
  double potential_energy_j() const {
    double e = 0.0;
    for (index_t i = 0; i < particles.size(); ++i) e -= particles.mass_kg[i] * gravity_mps2.dot(particles.position_m.col(i));
    return e;
  }

  /// Advance n steps.
  void run(std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) step();
  }

  /// \brief Call after editing particles in place (radii, masses, positions; a packing does):
  /// the next step validates again and rebuilds the contacts. Set time_step.time_step_s to 0
  /// first to have the step estimated again for the new particles.
  void particles_changed() { prepared_ = false; }

  /// \brief Bond every contact now touching (cohesion policies only), as Yade's setCohesionNow.
  void bond_contacts()
    requires has_cohesion
  {
    if (!prepared_) prepare();
    for (std::size_t q = 0; q < pp_.size(); ++q)
      if (overlap_of(pp_.pairs[q]) > 0.0) pp_.history[q].bond = {true, false};
  }

  /// Current index of the particle with permanent id `pid`.
  index_t index_of(id_t pid) const {
    if (pid >= index_of_id_.size() || index_of_id_[pid] == invalid_index) return particles.index_of(pid);
    return index_of_id_[pid];
  }

  double time_s() const { return time_s_; }
  std::size_t step_count() const { return steps_; }
  std::size_t rebuild_count() const { return rebuilds_; }
  int threads_used() const { return threads_used_; }
  /// The force pass's particle ranges at the last rebuild: thread t owns [r[t], r[t + 1]) and the
  /// pairs whose smaller index is in it; about equal work each (balance_thread_ranges).
  const std::vector<index_t>& thread_ranges() const { return range_starts_; }
  double dt_s() const { return time_step.time_step_s; }
  /// The set-up estimate of the stable step [s] (assumed contacts).
  double setup_time_step_limit_s() const { return setup_limit_s_; }
  const contact_list_type& particle_contacts() const { return pp_; }
  /// \brief The state that evolves (particles, moving walls, the step, contact lists with their
  /// histories, the references of the next rebuild), for checkpoints; the scene's settings (laws,
  /// policies) come from the code that builds it. Read into a soil prepared from the same scene.
  template <class Archive>
  void state(Archive& ar) {
    ar(particles, walls, time_step.time_step_s, steps_, rebuilds_, time_s_, setup_limit_s_, wall_travel_m_, inv_mass_, reference_,
       wall_reference_, pp_, wp_, candidates_, index_of_id_);
    // the skin a search chose at the first prepare (from the radii then: a soil read back is prepared
    // on what its code builds, a pour's cloud before the radii grew, say)
    if constexpr (requires { search.skin; }) ar(search.skin);
    if constexpr (tracks_energy) ar(energy_);
    prepared_size_ = particles.size();
    // the per-pair scratch follows the lists read (a restored list need not have the size of the
    // scene's first one)
    pair_force_.resize(3, static_cast<Eigen::Index>(pp_.size()));
    pair_torque_.resize(3, 2 * static_cast<Eigen::Index>(pp_.size()));
    wall_force_.resize(3, static_cast<Eigen::Index>(wp_.size()));
    wall_torque_.resize(3, static_cast<Eigen::Index>(wp_.size()));
    // the wall loads of the last force evaluation, which wall_load_n reads before the next step (a
    // servo piston's force): a resumed run must read what the stopped one would have
    if (keep_wall_loads || tracks_energy) ar(wall_force_);
    balance_thread_ranges();  // for the lists read (not stored: they follow from them; writing, the same again)
  }
  const contact_list_type& wall_contacts() const { return wp_; }

  /// \brief The springs of the contacts that hold any (dem::ContactSprings: by particle id, the
  /// walls by their planes), for a packing to keep (dem::save_packing).
  ContactSprings contact_springs() const {
    ContactSprings out;
    for (std::size_t q = 0; q < pp_.size(); ++q) {
      const History& h = pp_.history[q];
      if (!holds_springs(h)) continue;
      const auto [i, j] = pp_.pairs[q];  // oriented by id (rebuild): a < b
      out.pairs.push_back({particles.id[i], particles.id[j], h.spring_m, rolling_angle_of(h)});
    }
    for (std::size_t q = 0; q < wp_.size(); ++q) {
      const History& h = wp_.history[q];
      if (!holds_springs(h)) continue;
      const auto [i, w] = wp_.pairs[q];
      out.walls.push_back({particles.id[i], walls[w].normal, walls[w].point_m, h.spring_m, rolling_angle_of(h)});
    }
    return out;
  }

  /// \brief Start from `springs` (another soil's contact_springs(), a packing's, over the same
  /// particle ids): the pairs that are candidates at the next prepare keep them instead of starting
  /// from zero. A wall contact goes to the wall in its wall's plane that its particle touches then
  /// (a floor cut in two by a fault: the piece under it) and is left out where there is none. The
  /// rolling angles are left out in a soil without a rolling model; cohesive bonds and the energy
  /// account's memory are not carried (they start afresh, as in a new contact).
  void adopt_contact_springs(const ContactSprings& springs) {
    std::vector<std::uint64_t> keys;
    std::vector<History> histories;
    for (const PairSpring& s : springs.pairs) {
      if (s.a == s.b) throw input_error("contact_springs.pairs (a == b)", static_cast<double>(s.a), "two different particle ids");
      const bool flip = s.a > s.b;  // the pair is oriented by id: the springs of b against a
      keys.push_back(flip ? contact::pair_key(s.b, s.a) : contact::pair_key(s.a, s.b));
      histories.push_back(history_of(flip ? Vec3(-s.spring_m) : s.spring_m, flip ? Vec3(-s.rolling_rad) : s.rolling_rad));
    }
    pp_.adopt(std::move(keys), std::move(histories));
    adopted_walls_ = springs.walls;  // matched at the prepare, when this soil's walls are set (a simulator sets them there)
    prepared_ = false;
  }

  /// \brief The force the grains put on `walls[w]` at the last force evaluation [N]: minus the sum
  /// of its contacts' forces on them, in contact order (the same bits for any thread count). A
  /// triaxial cell's piston, a pullout box's floor: what a load cell on that part would read.
  Vec3 wall_load_n(std::size_t w) const {
    if (!tracks_energy && !keep_wall_loads)
      throw std::logic_error("Soil::wall_load_n: set keep_wall_loads = true before the steps whose wall loads you read");
    check::in_range("wall index", static_cast<double>(w), 0.0, static_cast<double>(walls.size()) - 1.0,
                    "[0, walls.size() - 1]");
    Vec3 f = Vec3::Zero();
    for (std::size_t q = 0; q < wp_.size(); ++q)
      if (wp_.pairs[q].j == w) f -= wall_force_.col(static_cast<Eigen::Index>(q));
    return f;
  }

  /// Particle-particle pairs now in contact (overlap > 0).
  std::size_t touching_pairs() const {
    std::size_t c = 0;
    for (const auto& p : pp_.pairs) c += overlap_of(p) > 0.0;
    return c;
  }

  /// The stable step of the current contacts, the smallest over particles [s] (in parallel; the
  /// smallest index wins a tie, so `worst` does not depend on the thread count).
  double current_time_step_limit_s(index_t* worst = nullptr) const {
    const auto n = static_cast<std::int64_t>(particles.size());
    double best = std::numeric_limits<double>::infinity();
    index_t best_i = invalid_index;
#pragma omp parallel
    {
      double mine = std::numeric_limits<double>::infinity();
      index_t mine_i = invalid_index;
#pragma omp for schedule(static) nowait
      for (std::int64_t k = 0; k < n; ++k) {
        const auto i = static_cast<index_t>(k);
        integrate::ModeSums sums(particles.mass_kg[i], particles.inertia_kgm2[i], particles.radius_m[i]);
        for (std::uint32_t e = pp_.gather_offsets[i]; e < pp_.gather_offsets[i + 1]; ++e) {
          const auto& p = pp_.pairs[pp_.gather_entries[e] >> 1];
          const index_t other = p.i == i ? p.j : p.i;
          const double ov = overlap_of(p);
          if (ov > 0.0) sums.add(modes_of(law, i, particles.radius_m[other], inv_mass_[other], 1.0 / particles.inertia_kgm2[other], ov));
        }
        for (std::uint32_t e = wp_.gather_offsets[i]; e < wp_.gather_offsets[i + 1]; ++e) {
          const auto& p = wp_.pairs[wp_.gather_entries[e] >> 1];
          const double ov = walls[p.j].touch(particles.position_m.col(i), particles.radius_m[i]).overlap_m;
          if (ov > 0.0) sums.add(modes_of(*wall_law, i, std::numeric_limits<double>::infinity(), 0.0, 0.0, ov));
        }
        const double limit = sums.limits().min();
        if (limit < mine || mine_i == invalid_index) {  // strictly smaller: the first index of a tie
          mine = limit;
          mine_i = i;
        }
      }
#pragma omp critical(pipedem_time_step_limit)
      if (mine_i != invalid_index && (best_i == invalid_index || mine < best || (mine == best && mine_i < best_i))) {
        best = mine;
        best_i = mine_i;
      }
    }
    if (best_i == invalid_index) return std::numeric_limits<double>::infinity();
    if (worst) *worst = best_i;
    return best;
  }

 private:
  void check_particles() const {
    const auto& p = particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      check::positive("particle.radius_m", p.radius_m[k]);
      check::positive("particle.mass_kg", p.mass_kg[k]);
      for (int c = 0; c < 3; ++c) {
        check::finite("particle.position_m", p.position_m(c, k));
        check::finite("particle.velocity_mps", p.velocity_mps(c, k));
        check::finite("particle.spin_radps", p.spin_radps(c, k));
      }
    }
  }

  double overlap_of(const contact::IndexPair& p) const {
    Vec3 d = particles.position_m.col(p.i) - particles.position_m.col(p.j);
    if constexpr (has_periodic) periodic.minimum_image(d);
    return particles.radius_m[p.i] + particles.radius_m[p.j] - d.norm();
  }

  /// The time-step view of one contact of particle i (other body given by radius and inverses).
  integrate::ContactModes modes_of(const Law& l, index_t i, double r_other, double inv_m_other, double inv_i_other,
                                   double overlap) const {
    const double ri = particles.radius_m[i];
    contact::Coefficients k;
    if (overlap > 0.0) {
      contact::ContactPoint c{Vec3::UnitZ(), overlap, Vec3::Zero(), Vec3::Zero(), ri, r_other, inv_mass_[i], inv_m_other};
      k = l.coefficients(c);
    } else {
      k = l.time_step_coefficients(ri, r_other, inv_mass_[i], inv_m_other);
    }
    integrate::ContactModes m;
    m.kn = k.kn_tangent;
    m.cn = k.cn;
    m.kt = k.kt;
    m.ct = k.ct;
    if constexpr (has_rolling) {
      m.kr = rolling.stiffness(k, ri, r_other);
      m.cr = rolling.damping();
    }
    m.inv_mass_other = inv_m_other;
    m.inv_inertia_other = inv_i_other;
    m.radius_other = std::isfinite(r_other) ? r_other : 0.0;
    return m;
  }

  /// Smallest stable step over the particles, each assumed to have `assumed_contacts` contacts with
  /// its own twin (and, where there are walls, as many with a wall), with the actual laws.
  double setup_time_step_limit() {
    inv_mass_ = particles.mass_kg.cwiseInverse();
    double best = std::numeric_limits<double>::infinity();
    const auto n_assumed = static_cast<std::size_t>(std::ceil(time_step.assumed_contacts));
    std::vector<integrate::ContactModes> modes;
    for (index_t i = 0; i < particles.size(); ++i) {
      const double r = particles.radius_m[i], m = particles.mass_kg[i], in = particles.inertia_kgm2[i];
      if constexpr (requires { law.rayleigh_time_step_s(r, m); }) {
        best = std::min(best, law.rayleigh_time_step_s(r, m));
        continue;
      }
      modes.assign(n_assumed, modes_of(law, i, r, 1.0 / m, 1.0 / in, 0.0));
      best = std::min(best, integrate::particle_limits(m, in, r, modes).min());
      if (!walls.empty()) {
        modes.assign(n_assumed, modes_of(*wall_law, i, std::numeric_limits<double>::infinity(), 0.0, 0.0, 0.0));
        best = std::min(best, integrate::particle_limits(m, in, r, modes).min());
      }
    }
    return best;
  }

  /// The integrator's opening half of every particle and, in the same pass, what decides a rebuild:
  /// whether some particle moved more than half the skin since the last one (with the walls'
  /// travel), and whether the state turned non-finite or a particle runs away (instability_error).
  bool open_step(double dt) {
    const double dt2 = dt * dt, runaway_fraction = time_step.runaway_fraction;
    double max_sq = 0.0;
    bool bad = false, runaway = false;
    // each thread on the particles of its force pass (thread_range), which its cache holds
#pragma omp parallel reduction(max : max_sq) reduction(|| : bad, runaway)
    {
      const auto [first, last] = thread_range();
      const double t0 = busy_clock_s();
      for (index_t k = first; k < last; ++k) {
        const auto i = static_cast<Eigen::Index>(k);
        integrator.first_half(particles, i, dt);
        const double d = (particles.position_m.col(i) - reference_.col(i)).squaredNorm();
        const double v2 = particles.velocity_mps.col(i).squaredNorm();
        bad = bad || !std::isfinite(d) || !std::isfinite(v2);
        runaway = runaway || v2 * dt2 > runaway_fraction * runaway_fraction * particles.radius_m[i] * particles.radius_m[i];
        max_sq = std::max(max_sq, d);
      }
      add_busy_s(busy_clock_s() - t0);
    }
    if (bad) report_non_finite();
    if (runaway) report_runaway();
    return std::sqrt(max_sq) + wall_travel_m_ > 0.5 * search.skin_m() || search.skin_m() == 0.0;
  }

  /// The integrator's closing half of every particle (after other bodies added their forces).
  void close_step(double dt) {
#pragma omp parallel
    {
      const auto [first, last] = thread_range();
      for (index_t k = first; k < last; ++k) integrator.second_half(particles, static_cast<Eigen::Index>(k), dt);
    }
  }

  /// Where thread t of `threads` starts: the ranges of the last rebuild (balance_thread_ranges), or
  /// equal counts for another thread count.
  index_t range_start(int t, int threads) const {
    const auto n = static_cast<std::uint64_t>(particles.size());
    if (range_starts_.size() == static_cast<std::size_t>(threads) + 1 && range_starts_.back() == static_cast<index_t>(n))
      return range_starts_[static_cast<std::size_t>(t)];
    return static_cast<index_t>(n * static_cast<std::uint64_t>(t) / static_cast<std::uint64_t>(threads));
  }
  /// This thread's particles [first, last). Call inside a parallel region.
  std::pair<index_t, index_t> thread_range() const {
    int thread = 0, threads = 1;
#if defined(_OPENMP)
    thread = omp_get_thread_num();
    threads = omp_get_num_threads();
#endif
    return {range_start(thread, threads), range_start(thread + 1, threads)};
  }

  /// A thread's clock for busy_s_ (0 without OpenMP, where nothing is balanced).
  static double busy_clock_s() {
#if defined(_OPENMP)
    return omp_get_wtime();
#else
    return 0.0;
#endif
  }
  /// Add to this thread's busy time since the last rebuild (a thread's own slot: no race).
  void add_busy_s(double s) {
#if defined(_OPENMP)
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    if (t < busy_s_.size()) busy_s_[t].s += s;
#else
    (void)s;
#endif
  }

  /// Stops the run while the state is still finite, so that the observers can write it.
  [[noreturn]] void report_runaway() const {
    const double dt = time_step.time_step_s, runaway_fraction = time_step.runaway_fraction;
    for (index_t i = 0; i < particles.size(); ++i) {
      const double moved = particles.velocity_mps.col(i).norm() * dt;
      if (moved > runaway_fraction * particles.radius_m[i]) {
        std::ostringstream s;
        s.precision(4);
        s << "moves " << moved << " m in one step, more than " << runaway_fraction << " of its radius " << particles.radius_m[i]
          << " m (speed " << particles.velocity_mps.col(i).norm() << " m/s): the step is too large for its contacts";
        throw instability_error(steps_, time_s_, "particle id " + std::to_string(particles.id[i]), s.str());
      }
    }
    throw instability_error(steps_, time_s_, "a particle", "moves more than half its radius in one step");
  }

  [[noreturn]] void report_non_finite() const {
    for (index_t i = 0; i < particles.size(); ++i)
      if (!particles.position_m.col(i).allFinite() || !particles.velocity_mps.col(i).allFinite())
        throw instability_error(steps_, time_s_, "particle id " + std::to_string(particles.id[i]),
                                "position or velocity is no longer finite (time step too large for the contacts?)");
    throw instability_error(steps_, time_s_, "a particle", "state is no longer finite");
  }

  search::SearchDomain domain() const {
    search::SearchDomain d;
    if constexpr (has_periodic) {
      d.periodic_axis = Periodic::axis;
      d.lo_m = periodic.lo_m;
      d.hi_m = periodic.hi_m;
    }
    return d;
  }

  /// adopt_contact_springs' wall contacts, each to the wall in its old wall's plane that its
  /// particle touches now, or left out.
  void adopt_wall_contacts() {
    const auto index_of_id = particles.indices_by_id();
    std::vector<std::uint64_t> keys;
    std::vector<History> histories;
    for (const WallSpring& s : adopted_walls_) {
      const auto at = index_of_id.find(s.particle);
      if (at == index_of_id.end()) continue;
      const auto i = static_cast<Eigen::Index>(at->second);
      for (std::size_t k = 0; k < walls.size(); ++k) {
        const walls::Wall& w = walls[k];
        const bool same_plane = w.normal.dot(s.wall_normal) > 1.0 - 1e-12 && std::abs(w.normal.dot(w.point_m - s.wall_point_m)) < 1e-9;
        if (same_plane && w.touch(particles.position_m.col(i), particles.radius_m[i]).overlap_m > 0.0) {
          keys.push_back(contact::pair_key(s.particle, static_cast<id_t>(k)));
          histories.push_back(history_of(s.spring_m, s.rolling_rad));
          break;
        }
      }
    }
    wp_.adopt(std::move(keys), std::move(histories));
    adopted_walls_.clear();
  }
  /// A contact's history with these springs (the rolling angle left out without a rolling model
  /// that keeps one).
  static History history_of(const Vec3& spring_m, const Vec3& rolling_rad) {
    History h;
    h.spring_m = spring_m;
    set_rolling_angle(h, rolling_rad);
    return h;
  }

  void rebuild() {
    if constexpr (has_periodic)
      for (index_t i = 0; i < particles.size(); ++i)
        particles.position_m(Periodic::axis, i) = periodic.wrap(particles.position_m(Periodic::axis, i));
    const double skin = search.skin_m();
    search.find_pairs(particles, domain(), skin, candidates_);
    if constexpr (requires { search.cell_of(); })
      if (reorder_by_cell) reorder(search.cell_of());
    fresh_.resize(candidates_.size());
    fresh_keys_.resize(candidates_.size());
    for (std::size_t q = 0; q < candidates_.size(); ++q) {
      index_t i = candidates_[q].i, j = candidates_[q].j;
      if (particles.id[i] > particles.id[j]) std::swap(i, j);  // orientation follows the ids
      fresh_[q] = {i, j};
      fresh_keys_[q] = contact::pair_key(particles.id[i], particles.id[j]);
    }
    keep_bonded(pp_);
    pp_.rebuild(fresh_, fresh_keys_, particles.size(), true);
    if (pp_.size() >= pair_index_limit)  // pair_block keeps two flags in an index's top bits
      throw std::length_error("pipedem::dem::Soil: " + std::to_string(pp_.size()) + " candidate particle pairs, more than the " +
                              std::to_string(pair_index_limit) + " a pair block indexes");
    fresh_.clear();
    fresh_keys_.clear();
    keep_bonded(wp_);
    add_wall_candidates(skin);
    wp_.rebuild(fresh_, fresh_keys_, particles.size(), false);
    pair_force_.resize(3, static_cast<Eigen::Index>(pp_.size()));
    pair_torque_.resize(3, 2 * static_cast<Eigen::Index>(pp_.size()));
    wall_force_.resize(3, static_cast<Eigen::Index>(wp_.size()));
    wall_torque_.resize(3, static_cast<Eigen::Index>(wp_.size()));
    reference_ = particles.position_m;
    for (std::size_t w = 0; w < walls.size(); ++w) wall_reference_[w] = walls[w].point_m;
    wall_travel_m_ = 0.0;
    ++rebuilds_;
#if defined(_OPENMP)
#pragma omp parallel
#pragma omp single
    threads_used_ = omp_get_num_threads();
#endif
    balance_thread_ranges();
    if (time_step.recheck_at_rebuild && !time_step.force && steps_ > 0) {
      index_t worst = 0;
      const double limit = current_time_step_limit_s(&worst);
      if (time_step.time_step_s > limit) {
        std::ostringstream s;
        s << "time step " << time_step.time_step_s << " s is above the stable limit " << limit
          << " s of its current contacts";
        throw instability_error(steps_, time_s_, "particle id " + std::to_string(particles.id[worst]), s.str());
      }
    }
  }

  /// \brief The force pass's particle ranges, one a thread, of about equal work as the fresh lists
  /// count it: a particle, each pair it owns (its smaller index), more for those that touch now,
  /// and its wall pairs. A bed's contacts need not be spread evenly through it, and in cell order
  /// (z slowest) equal particle counts gave one thread 7.7 times the touching pairs of the other
  /// (paper 000's full scale at 52 ms, its top metre falling onto the pipe: docs/reverse_fault.md).
  /// The model's counts miss what costs differ between the ranges (their share of sliding or
  /// shared pairs, whose caches), so each thread's measured busy time since the last rebuild (its
  /// waits at barriers left out) corrects its range's share of the counted work: a thread that
  /// took longer per unit of work gets less, by half the step to equal times (smoothed against the
  /// timer's noise). Which thread computes a pair changes no bit (compute_forces), so neither does
  /// this: the ranges follow the clock, the results do not.
  void balance_thread_ranges() {
    const auto n = static_cast<std::size_t>(particles.size());
    std::size_t threads = 1;
#if defined(_OPENMP)
    threads = static_cast<std::size_t>(omp_get_max_threads());  // what the force pass's region will have
#endif
    range_starts_.assign(threads + 1, static_cast<index_t>(n));
    range_starts_[0] = 0;
    update_shares(threads);
    if (threads < 2 || n == 0) return;
    // relative costs, from the settle bench's profile: a touching pair's kernel about four times a
    // particle's passes, a candidate's test one
    constexpr double particle_cost = 1.0, candidate_cost = 0.5, touching_cost = 4.0, wall_pair_cost = 2.0;
    work_.assign(n, particle_cost);
    for (std::size_t q = 0; q < pp_.size(); ++q) {
      const auto& p = pp_.pairs[q];
      bool touches = overlap_of(p) > 0.0;
      if constexpr (has_cohesion) touches = touches || pp_.history[q].bond.bonded;
      work_[std::min(p.i, p.j)] += candidate_cost + (touches ? touching_cost : 0.0);
    }
    for (std::size_t q = 0; q < wp_.size(); ++q) work_[wp_.pairs[q].i] += wall_pair_cost;
    double total = 0.0;
    for (double w : work_) total += w;
    double sum = 0.0;
    std::size_t t = 1;
    double target = share_[0];
    for (std::size_t k = 0; k < n && t < threads; ++k) {
      sum += work_[k];
      while (t < threads && sum >= total * target) {
        range_starts_[t++] = static_cast<index_t>(k + 1);
        if (t < threads) target += share_[t - 1];
      }
    }
  }

  /// Each range's share of the counted work for `threads` threads, from the busy times measured
  /// since the last call (equal shares at first or for a new thread count); the times restart.
  void update_shares(std::size_t threads) {
    if (share_.size() != threads) {
      share_.assign(threads, 1.0 / static_cast<double>(threads));
    } else if (threads > 1 && std::all_of(busy_s_.begin(), busy_s_.end(), [](const BusyTime& b) { return b.s > 0.0; })) {
      // time per unit share r_t = busy_t / share_t; equal times want shares in proportion to 1 / r_t
      std::vector<double>& wanted = work_;  // scratch, refilled below
      wanted.resize(threads);
      double sum = 0.0;
      for (std::size_t t = 0; t < threads; ++t) sum += wanted[t] = share_[t] / busy_s_[t].s;
      double total = 0.0;
      for (std::size_t t = 0; t < threads; ++t) {
        const double equal = 1.0 / static_cast<double>(threads);
        share_[t] = std::clamp(0.5 * (share_[t] + wanted[t] / sum), 0.25 * equal, 4.0 * equal);
        total += share_[t];
      }
      for (double& x : share_) x /= total;
    }
    busy_s_.assign(threads, BusyTime{});
  }

  /// A bond holds its pair in the list however far it stretches: carry the bonded pairs of `list`
  /// into the fresh candidates (duplicates are merged by key).
  void keep_bonded(const contact_list_type& list) {
    if constexpr (has_cohesion)
      for (std::size_t q = 0; q < list.size(); ++q)
        if (list.history[q].bond.bonded) {
          fresh_.push_back(list.pairs[q]);
          fresh_keys_.push_back(list.keys[q]);
        }
  }

  /// Append every particle-wall pair within the skin, in particle order and wall order (two
  /// parallel passes: count, then fill).
  void add_wall_candidates(double skin) {
    const auto n = static_cast<std::int64_t>(particles.size());
    const std::size_t base = fresh_.size();
    wall_count_.assign(static_cast<std::size_t>(n) + 1, 0);
    const auto near = [&](index_t i, std::size_t w) {
      return walls[w].touch(particles.position_m.col(i), particles.radius_m[i] + skin).overlap_m > 0.0;
    };
#pragma omp parallel for schedule(static)
    for (std::int64_t k = 0; k < n; ++k)
      for (std::size_t w = 0; w < walls.size(); ++w) wall_count_[static_cast<std::size_t>(k) + 1] += near(static_cast<index_t>(k), w);
    for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) wall_count_[k + 1] += wall_count_[k];
    fresh_.resize(base + wall_count_.back());
    fresh_keys_.resize(base + wall_count_.back());
#pragma omp parallel for schedule(static)
    for (std::int64_t k = 0; k < n; ++k) {
      const auto i = static_cast<index_t>(k);
      std::size_t slot = base + wall_count_[static_cast<std::size_t>(k)];
      for (std::size_t w = 0; w < walls.size(); ++w)
        if (near(i, w)) {
          fresh_[slot] = {i, static_cast<index_t>(w)};
          fresh_keys_[slot++] = contact::pair_key(particles.id[i], static_cast<id_t>(w));
        }
    }
  }

  /// Put the particles in cell order (a counting sort, stable) and re-point everything that holds
  /// indices: the fresh candidates and the old lists (their keys, by id, stay).
  void reorder(const std::vector<std::uint32_t>& cell) {
    const auto n = particles.size();
    if (cell.size() != n) return;  // the search binned nothing (fewer than two particles)
    std::uint32_t cells = 0;
    for (auto c : cell) cells = std::max(cells, c + 1);
    start_.assign(cells + 1, 0);
    for (auto c : cell) ++start_[c + 1];
    for (std::uint32_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
    order_.resize(n);
    for (index_t i = 0; i < n; ++i) order_[start_[cell[i]]++] = i;
    bool identity = true;
    for (index_t k = 0; k < n && identity; ++k) identity = order_[k] == k;
    if (!identity) {
      particles.permute(order_);
      new_index_.resize(n);
      for (index_t k = 0; k < n; ++k) new_index_[order_[k]] = k;
      for (auto& c : candidates_) {
        c.i = new_index_[c.i];
        c.j = new_index_[c.j];
      }
      pp_.reindex(new_index_, true);
      wp_.reindex(new_index_, false);
      inv_mass_ = particles.mass_kg.cwiseInverse();
    }
    index_of_id_.assign(n, invalid_index);
    for (index_t k = 0; k < n; ++k)
      if (particles.id[k] < n) index_of_id_[particles.id[k]] = k;
  }

  /// What a contact answers, the same for particle pairs and wall pairs.
  struct Response {
    contact::ForceResult force;
    Vec3 rolling_moment_nm;  ///< on body i (zero without rolling resistance)
    // energy tracking only: the rolling dashpot's and (while it slides) the rolling slider's parts of
    // the moment, the rolling spring's energy and what it gave up while sliding
    Vec3 rolling_dashpot_nm, rolling_slider_nm;
    double rolling_stored_j, rolling_released_j;
  };

  /// \brief The response of one contact under law `l`: bonds form (on new contacts, if asked),
  /// limit and break; the frictional kernel; the rolling moment. The history is updated in place.
  PIPEDEM_INLINE Response respond(const Law& l, const contact::ContactPoint& c, History& h, double dt, double min_fn) const {
    const contact::Coefficients k = l.coefficients(c);
    contact::BondLimits bond{};
    if constexpr (has_cohesion) {
      if (!h.bond.bonded && !h.bond.broken && cohesion.bond_new_contacts && c.overlap_m > 0.0) h.bond.bonded = true;
      bond = cohesion.limits(c, h.bond);
    }
    Response out;
    if constexpr (tracks_energy) out.force = contact::frictional_force<true>(k, min_fn, c, h.spring_m, dt, bond, h.energy.tangential);
    else out.force = contact::frictional_force<false>(k, min_fn, c, h.spring_m, dt, bond);
    out.rolling_moment_nm.setZero();
    if constexpr (has_cohesion)
      if (out.force.bond_broken) h.bond = {false, true};
    if constexpr (tracks_energy && has_rolling) {
      const contact::RollingParts rp = contact::rolling_parts(rolling, c, k, out.force.normal_n, h.rolling, dt, h.energy.rolling);
      out.rolling_moment_nm = rp.moment_nm;
      out.rolling_dashpot_nm = rp.dashpot_nm;
      out.rolling_slider_nm = rp.slider_nm;
      out.rolling_stored_j = rp.stored_j;
      out.rolling_released_j = rp.released_j;
    } else if constexpr (has_rolling) {
      out.rolling_moment_nm = rolling.moment(c, k, out.force.normal_n, h.rolling, dt);
    } else if constexpr (tracks_energy) {
      out.rolling_dashpot_nm.setZero();
      out.rolling_slider_nm.setZero();
      out.rolling_stored_j = out.rolling_released_j = 0.0;
    }
    if constexpr (tracks_energy) {
      h.energy.tangential_j = 0.5 * k.kt * h.spring_m.squaredNorm();
      h.energy.rolling_j = out.rolling_stored_j;
    }
    return out;
  }

  /// Which pairs of a block a scattering thread takes (see compute_forces).
  enum class Pass {
    shared,  ///< only those it shares with a later thread's particles, into the pair arrays
    own      ///< all of them, the shared ones' smaller-index part from the pair arrays
  };

  /// \brief A block of particle-particle pairs [q0, q1): forces on i, torques on i and j, updated
  /// histories. Into the pair arrays for the gather, or (Scatter) added to the particles' sums at
  /// once, in pair order. Scattering, a pair whose larger index is `shared_from` or beyond is shared
  /// with a later thread's particles: the shared pass computes it into the pair arrays, and the own
  /// pass adds only its smaller-index part, in its place in the order. Three loops: the first finds
  /// which pairs touch (lists without a branch), the second takes the square roots and reciprocals of
  /// their distances in a loop of nothing else (the compiler keeps several in flight), the third
  /// computes only the touching pairs, so none mispredicts on the mix. Not inlined, and the third loop
  /// never asks which pass it is in: both passes run the one compiled kernel, so a shared pair is
  /// rounded as it would be in a one-thread run, also where the compiler fuses products (FMA).
  template <bool Scatter>
  PIPEDEM_NOINLINE void pair_block(std::size_t q0, std::size_t q1, [[maybe_unused]] index_t shared_from,
                                   [[maybe_unused]] Pass pass, double dt, double min_fn) {
    constexpr std::uint32_t shared_bit = 1u << 31, from_arrays_bit = 1u << 30, index_bits = from_arrays_bit - 1;
    static_assert(pair_index_limit == from_arrays_bit);
    std::array<std::uint32_t, pair_block_size> touching, apart;
    std::array<double, pair_block_size> dist, inv_dist;
    std::size_t n_touching = 0, n_apart = 0;
    [[maybe_unused]] const bool own = pass == Pass::own;
    for (std::size_t q = q0; q < q1; ++q) {
      const auto [i, j] = pp_.pairs[q];
      Vec3 d = particles.position_m.col(i) - particles.position_m.col(j);
      if constexpr (has_periodic) periodic.minimum_image(d);
      const double rs = particles.radius_m[i] + particles.radius_m[j];
      dist[n_touching] = d.squaredNorm();
      bool touches = dist[n_touching] < rs * rs;
      if constexpr (has_cohesion) touches = touches | pp_.history[q].bond.bonded;  // no branch: which pairs touch is a coin toss
      bool computed = touches, ended = !touches;
      std::uint32_t entry = static_cast<std::uint32_t>(q);
      if constexpr (Scatter) {
        // own pass: every touching or shared pair (a shared one from the arrays); shared pass: only
        // the shared ones (bools combined without a branch)
        const bool shared = std::max(i, j) >= shared_from;
        computed = (touches & (own | shared)) | (own & shared);
        ended = !touches & (own != shared);
        entry |= (shared ? shared_bit : 0u) | ((own & shared) ? from_arrays_bit : 0u);
      }
      touching[n_touching] = apart[n_apart] = entry;
      n_touching += computed;
      n_apart += ended;
    }
    if (Scatter && own) {
      for (std::size_t k = 0; k < n_apart; ++k) pair_apart<Scatter>(apart[k] & index_bits);
    } else {
      for (std::size_t k = 0; k < n_apart; ++k) pair_apart<false>(apart[k] & index_bits);
    }
    {  // Eigen's packets: two or more square roots and divisions per instruction, correctly rounded as one by one
      const auto n = static_cast<Eigen::Index>(n_touching);
      Eigen::Map<Eigen::ArrayXd> r(dist.data(), n);
      r = r.sqrt();
      Eigen::Map<Eigen::ArrayXd>(inv_dist.data(), n) = r.inverse();  // one division, not three
    }
    for (std::size_t k = 0; k < n_touching; ++k) {
      const std::uint32_t e = touching[k];
      const std::size_t q = e & index_bits;
      if constexpr (!Scatter) {
        pair_kernel<false>(q, dist[k], inv_dist[k], dt, min_fn);
      } else {
        const auto [i, j] = pp_.pairs[q];
        const auto qi = static_cast<Eigen::Index>(q);
        if (e & from_arrays_bit) {  // a shared pair (rare: it spans two threads' particles)
          if (i < j) {
            particles.force_n.col(i) += pair_force_.col(qi);
            particles.torque_nm.col(i) += pair_torque_.col(2 * qi);
          } else {
            particles.force_n.col(j) -= pair_force_.col(qi);
            particles.torque_nm.col(j) += pair_torque_.col(2 * qi + 1);
          }
          continue;
        }
        const PairSums sum = pair_kernel<true>(q, dist[k], inv_dist[k], dt, min_fn);
        if (e & shared_bit) {  // the shared pass
          pair_force_.col(qi) = sum.force_on_i_n;
          pair_torque_.col(2 * qi) = sum.torque_i_nm;
          pair_torque_.col(2 * qi + 1) = sum.torque_j_nm;
        } else {
          particles.force_n.col(i) += sum.force_on_i_n;
          particles.force_n.col(j) -= sum.force_on_i_n;
          particles.torque_nm.col(i) += sum.torque_i_nm;
          particles.torque_nm.col(j) += sum.torque_j_nm;
        }
      }
    }
  }

  /// A pair that does not touch: its history ends (and, into the arrays, its forces are zero).
  template <bool Scatter>
  void pair_apart(std::size_t q) {
    History& h = pp_.history[q];
    if constexpr (!Scatter) {
      const auto qi = static_cast<Eigen::Index>(q);
      pair_force_.col(qi).setZero();
      pair_torque_.col(2 * qi).setZero();
      pair_torque_.col(2 * qi + 1).setZero();
      if constexpr (tracks_energy) energy_dropped(energy_.pairs, qi, 2 * qi, 2 * qi + 1, h);
    }
    h = History{};
  }
  static constexpr std::size_t pair_block_size = 256;
  static constexpr std::size_t pair_index_limit = std::size_t{1} << 30;

  /// What a particle pair adds to its particles' sums.
  struct PairSums {
    Vec3 force_on_i_n, torque_i_nm, torque_j_nm;
  };

  /// One particle-particle pair that touches (or is bonded), its centres `dist` apart: returned
  /// (Scatter), or into the pair arrays with its energy parts. See pair_block.
  template <bool Scatter>
  PIPEDEM_INLINE PairSums pair_kernel(std::size_t q, double dist, double inv_dist, double dt, double min_fn) {
    const auto [i, j] = pp_.pairs[q];
    History& h = pp_.history[q];
    const auto qi = static_cast<Eigen::Index>(q);
    Vec3 d = particles.position_m.col(i) - particles.position_m.col(j);
    if constexpr (has_periodic) periodic.minimum_image(d);
    const double ri = particles.radius_m[i], rj = particles.radius_m[j];
    const Vec3 n = d * inv_dist;
    const double overlap = ri + rj - dist;
    const double li = ri - 0.5 * overlap, lj = rj - 0.5 * overlap;  // centre to contact point
    const Vec3 wi = particles.spin_radps.col(i), wj = particles.spin_radps.col(j);
    const Vec3 v = particles.velocity_mps.col(i) - particles.velocity_mps.col(j) - (li * wi + lj * wj).cross(n);
    const contact::ContactPoint c{n, overlap, v, wi - wj, ri, rj, inv_mass_[i], inv_mass_[j]};
    const Response r = respond(law, c, h, dt, min_fn);
    const Vec3 nxt = n.cross(r.force.tangential_n);
    PairSums sum{r.force.force_on_i_n, -li * nxt, -lj * nxt};
    if constexpr (has_rolling) {
      sum.torque_i_nm += r.rolling_moment_nm;
      sum.torque_j_nm -= r.rolling_moment_nm;
    }
    // a pair's sums go into its particles' sums at once, or through the pair arrays: rounded here,
    // they are the same in both (an FMA would otherwise fuse the last products into the first)
    round_here(sum.force_on_i_n);
    round_here(sum.torque_i_nm);
    round_here(sum.torque_j_nm);
    if constexpr (Scatter) return sum;
    pair_force_.col(qi) = sum.force_on_i_n;
    pair_torque_.col(2 * qi) = sum.torque_i_nm;
    pair_torque_.col(2 * qi + 1) = sum.torque_j_nm;
    if constexpr (tracks_energy) {
      auto& e = energy_.pairs;
      const Vec3 td = n.cross(r.force.dashpot_n), ts = n.cross(r.force.slider_n);  // the normal parts drop out
      e.dashpot_n.col(qi) = r.force.dashpot_n;
      e.dashpot_nm.col(2 * qi) = -li * td + r.rolling_dashpot_nm;
      e.dashpot_nm.col(2 * qi + 1) = -lj * td - r.rolling_dashpot_nm;
      e.slider_n.col(qi) = r.force.slider_n;
      e.slider_nm.col(2 * qi) = -li * ts;
      e.slider_nm.col(2 * qi + 1) = -lj * ts;
      if constexpr (has_rolling) {
        e.rolling_slider_nm.col(2 * qi) = r.rolling_slider_nm;
        e.rolling_slider_nm.col(2 * qi + 1) = -r.rolling_slider_nm;
      }
      e.stored_j[qi] = r.force.stored_j + r.rolling_stored_j;
      e.released_j[qi] = r.force.released_j;
      e.rolling_released_j[qi] = r.rolling_released_j;
    }
    return sum;
  }

  /// An energy-tracking contact that ends: nothing acts, nothing is stored; its shear springs'
  /// energy is given up (the model drops them), to the sliders' account, with the work a sticking
  /// spring's force did since its last evaluation (contact::released_at_end_j).
  template <class ContactEnergy>
  PIPEDEM_INLINE static void energy_dropped(ContactEnergy& e, Eigen::Index q, Eigen::Index torque_i, Eigen::Index torque_j,
                                            const History& h) {
    e.dashpot_n.col(q).setZero();
    e.slider_n.col(q).setZero();
    for (const Eigen::Index t : {torque_i, torque_j}) {
      e.dashpot_nm.col(t).setZero();
      e.slider_nm.col(t).setZero();
      if constexpr (has_rolling) e.rolling_slider_nm.col(t).setZero();
    }
    e.stored_j[q] = 0.0;
    e.released_j[q] = contact::released_at_end_j(h.energy.tangential_j, h.energy.tangential);
    e.rolling_released_j[q] = contact::released_at_end_j(h.energy.rolling_j, h.energy.rolling);
  }

  /// One particle-wall pair (Scatter: as pair_kernel).
  template <bool Scatter>
  PIPEDEM_INLINE void wall_kernel(std::size_t q, double dt, double min_fn) {
    const auto [i, w] = wp_.pairs[q];
    History& h = wp_.history[q];
    const auto qi = static_cast<Eigen::Index>(q);
    const walls::Wall& wall = walls[w];
    const double ri = particles.radius_m[i];
    const auto t = wall.touch(particles.position_m.col(i), ri);
    bool bonded = false;
    if constexpr (has_cohesion) bonded = h.bond.bonded;
    if (t.overlap_m <= 0.0 && !bonded) {
      if constexpr (Scatter) {
        if (keep_wall_loads) wall_force_.col(qi).setZero();
        h = History{};
        return;
      }
      wall_force_.col(qi).setZero();
      wall_torque_.col(qi).setZero();
      if constexpr (tracks_energy) energy_dropped(energy_.walls, qi, qi, qi, h);
      h = History{};
      return;
    }
    const double li = t.lever_m;
    const Vec3 wi = particles.spin_radps.col(i);
    const Vec3 v = particles.velocity_mps.col(i) - li * wi.cross(t.normal) - wall.velocity_mps;
    const contact::ContactPoint c{t.normal, t.overlap_m, v, wi, ri, std::numeric_limits<double>::infinity(),
                                  inv_mass_[i], 0.0};
    const Response r = respond(*wall_law, c, h, dt, min_fn);
    Vec3 ti = -li * t.normal.cross(r.force.tangential_n);
    if constexpr (has_rolling) ti += r.rolling_moment_nm;
    if (!Scatter || keep_wall_loads) wall_force_.col(qi) = r.force.force_on_i_n;
    if constexpr (Scatter) {
      particles.force_n.col(i) += r.force.force_on_i_n;
      particles.torque_nm.col(i) += ti;
      return;
    }
    wall_torque_.col(qi) = ti;
    if constexpr (tracks_energy) {
      auto& e = energy_.walls;
      e.dashpot_n.col(qi) = r.force.dashpot_n;
      e.dashpot_nm.col(qi) = -li * t.normal.cross(r.force.dashpot_n) + r.rolling_dashpot_nm;
      e.slider_n.col(qi) = r.force.slider_n;
      e.slider_nm.col(qi) = -li * t.normal.cross(r.force.slider_n);
      if constexpr (has_rolling) e.rolling_slider_nm.col(qi) = r.rolling_slider_nm;
      e.stored_j[qi] = r.force.stored_j + r.rolling_stored_j;
      e.released_j[qi] = r.force.released_j;
      e.rolling_released_j[qi] = r.rolling_released_j;
    }
  }

  /// Contact forces of the current state; `wall_dt` is the time over which they act (for the work
  /// of moving walls in an energy-tracking soil). With Close, each particle also takes its closing
  /// half step as soon as its forces are summed.
  template <bool Close>
  void compute_forces([[maybe_unused]] double wall_dt) {
    const double dt = time_step.time_step_s;
    if constexpr (tracks_energy) energy_resize();
    const double min_fn = law.min_normal_force_n(), min_fn_wall = wall_law->min_normal_force_n();
    const auto np = static_cast<std::int64_t>(pp_.size());
    const auto nw = static_cast<std::int64_t>(wp_.size());
    const auto n = static_cast<std::int64_t>(particles.size());
    if constexpr (!tracks_energy) {
      // Each thread owns a contiguous range of particles and the pairs whose smaller index is in it
      // (memory order), and adds each pair to its particles at once, in pair order: for every
      // particle that is the order of the other body's index, the order of the gather table
      // (contact_list.hpp). A pair that reaches into a later range is computed first into the pair
      // arrays; the later thread adds it first (its smaller index comes first) and the owner in its
      // place. Same terms in the same order for every particle, so the same bits for any thread
      // count, with no gather pass and (one thread) no pair arrays.
#pragma omp parallel
      {
        int thread = 0, threads = 1;
#if defined(_OPENMP)
        thread = omp_get_thread_num();
        threads = omp_get_num_threads();
#endif
        const auto [first, last] = thread_range();
        double t0 = busy_clock_s();
        const auto lo = [](const contact::IndexPair& p) { return std::min(p.i, p.j); };
        const std::size_t q0 = first_pair(pp_, first, lo), q1 = first_pair(pp_, last, lo);
        if (threads > 1) {
          // The shared pairs of a boundary lie within the list's largest index gap before it. The
          // threads on either side of it compute them into the pair arrays, the lower one the first
          // 60 % of that stretch, the upper one the rest, where the shared pairs are denser (each
          // pair by itself, so either thread gives the same bits): neither waits long at the barrier.
          const auto shared_part = [&](index_t range_first, index_t boundary, bool upper) {
            const std::size_t end = first_pair(pp_, boundary, lo);
            const std::size_t tail = first_pair(pp_, boundary - std::min(boundary - range_first, pp_.largest_gap), lo);
            const std::size_t split = tail + (end - tail) * 3 / 5;
            const std::size_t a = upper ? split : tail, z = upper ? end : split;
            for (std::size_t q = a; q < z; q += pair_block_size)
              pair_block<true>(q, std::min(z, q + pair_block_size), boundary, Pass::shared, dt, min_fn);
          };
          if (thread + 1 < threads) shared_part(first, last, false);
          if (thread > 0) shared_part(range_start(thread - 1, threads), first, true);
          add_busy_s(busy_clock_s() - t0);
#pragma omp barrier
          t0 = busy_clock_s();
        }
        for (index_t k = first; k < last; ++k) {
          const auto i = static_cast<Eigen::Index>(k);
          Vec3 f = particles.mass_kg[i] * gravity_mps2;
          Vec3 t = Vec3::Zero();
          // the pairs with an earlier thread's particles lead the particle's entries (none for the
          // first thread, and none further than the list's largest index gap past the range's start)
          const bool reaches_back = thread > 0 && k - first < pp_.largest_gap;
          const std::uint32_t e1 = reaches_back ? pp_.gather_offsets[k + 1] : 0;
          for (std::uint32_t e = pp_.gather_offsets[k]; e < e1; ++e) {
            const std::uint32_t entry = pp_.gather_entries[e];
            if (lo(pp_.pairs[entry >> 1]) >= first) break;
            const double sign = 1.0 - 2.0 * static_cast<double>(entry & 1u);
            f += sign * pair_force_.col(static_cast<Eigen::Index>(entry >> 1));
            t += pair_torque_.col(static_cast<Eigen::Index>(entry));
          }
          particles.force_n.col(i) = f;
          particles.torque_nm.col(i) = t;
        }
        for (std::size_t q = q0; q < q1; q += pair_block_size)
          pair_block<true>(q, std::min(q1, q + pair_block_size), last, Pass::own, dt, min_fn);
        const auto by_particle = [](const contact::IndexPair& p) { return p.i; };
        const std::size_t w1 = first_pair(wp_, last, by_particle);
        for (std::size_t q = first_pair(wp_, first, by_particle); q < w1; ++q) wall_kernel<true>(q, dt, min_fn_wall);
        if constexpr (Close)
          for (index_t k = first; k < last; ++k) integrator.second_half(particles, static_cast<Eigen::Index>(k), dt);
        add_busy_s(busy_clock_s() - t0);
      }
      return;
    }
#pragma omp parallel
    {
      const std::int64_t blocks = (np + static_cast<std::int64_t>(pair_block_size) - 1) / static_cast<std::int64_t>(pair_block_size);
#pragma omp for schedule(static) nowait
      for (std::int64_t b = 0; b < blocks; ++b) {
        const auto q0 = static_cast<std::size_t>(b) * pair_block_size;
        pair_block<false>(q0, std::min(static_cast<std::size_t>(np), q0 + pair_block_size), 0, Pass::own, dt, min_fn);
      }
#pragma omp for schedule(static)
      for (std::int64_t q = 0; q < nw; ++q) wall_kernel<false>(static_cast<std::size_t>(q), dt, min_fn_wall);
      // gather: each particle sums its pairs in the order of the gather table
#pragma omp for schedule(static)
      for (std::int64_t k = 0; k < n; ++k) {
        const auto i = static_cast<Eigen::Index>(k);
        Vec3 f = particles.mass_kg[i] * gravity_mps2;
        Vec3 t = Vec3::Zero();
        for (std::uint32_t e = pp_.gather_offsets[k]; e < pp_.gather_offsets[k + 1]; ++e) {
          // entry = 2 q + (particle is j): the force enters with sign +1 or -1, the torque column is the entry
          const std::uint32_t entry = pp_.gather_entries[e];
          const double sign = 1.0 - 2.0 * static_cast<double>(entry & 1u);
          f += sign * pair_force_.col(static_cast<Eigen::Index>(entry >> 1));
          t += pair_torque_.col(static_cast<Eigen::Index>(entry));
        }
        for (std::uint32_t e = wp_.gather_offsets[k]; e < wp_.gather_offsets[k + 1]; ++e) {
          const auto q = static_cast<Eigen::Index>(wp_.gather_entries[e] >> 1);
          f += wall_force_.col(q);
          t += wall_torque_.col(q);
        }
        particles.force_n.col(i) = f;
        particles.torque_nm.col(i) = t;
        if constexpr (tracks_energy) energy_gather(k);
        if constexpr (Close) integrator.second_half(particles, i, dt);
      }
    }
    if constexpr (tracks_energy) energy_tally(wall_dt);
  }

  /// The first pair of `list` (memory order) whose `key` index is `k` or more.
  template <class Key>
  static std::size_t first_pair(const contact_list_type& list, index_t k, Key key) {
    const auto it = std::partition_point(list.pairs.begin(), list.pairs.end(),
                                         [&](const contact::IndexPair& p) { return key(p) < k; });
    return static_cast<std::size_t>(it - list.pairs.begin());
  }

  /// Size the energy work space to the pair lists and the particles.
  void energy_resize()
    requires tracks_energy
  {
    const auto np = static_cast<Eigen::Index>(pp_.size()), nw = static_cast<Eigen::Index>(wp_.size());
    const auto n = static_cast<Eigen::Index>(particles.size());
    energy_.pairs.resize(np, 2 * np, has_rolling);
    energy_.walls.resize(nw, nw, has_rolling);
    for (Mat3X* m : {&energy_.dashpot_n, &energy_.dashpot_nm, &energy_.slider_n, &energy_.slider_nm}) m->resize(3, n);
    if constexpr (has_rolling) energy_.rolling_slider_nm.resize(3, n);
  }

  /// Particle k's non-conservative forces and torques, summed in the gather table's order.
  PIPEDEM_INLINE void energy_gather(std::int64_t k)
    requires tracks_energy
  {
    const auto& ep = energy_.pairs;
    const auto& ew = energy_.walls;
    Vec3 fd = Vec3::Zero(), td = Vec3::Zero(), fs = Vec3::Zero(), ts = Vec3::Zero(), tr = Vec3::Zero();
    for (std::uint32_t g = pp_.gather_offsets[k]; g < pp_.gather_offsets[k + 1]; ++g) {
      const std::uint32_t entry = pp_.gather_entries[g];
      const double sign = 1.0 - 2.0 * static_cast<double>(entry & 1u);
      const auto q = static_cast<Eigen::Index>(entry >> 1), t = static_cast<Eigen::Index>(entry);
      fd += sign * ep.dashpot_n.col(q);
      fs += sign * ep.slider_n.col(q);
      td += ep.dashpot_nm.col(t);
      ts += ep.slider_nm.col(t);
      if constexpr (has_rolling) tr += ep.rolling_slider_nm.col(t);
    }
    for (std::uint32_t g = wp_.gather_offsets[k]; g < wp_.gather_offsets[k + 1]; ++g) {
      const auto q = static_cast<Eigen::Index>(wp_.gather_entries[g] >> 1);
      fd += ew.dashpot_n.col(q);
      fs += ew.slider_n.col(q);
      td += ew.dashpot_nm.col(q);
      ts += ew.slider_nm.col(q);
      if constexpr (has_rolling) tr += ew.rolling_slider_nm.col(q);
    }
    const auto i = static_cast<Eigen::Index>(k);
    energy_.dashpot_n.col(i) = fd;
    energy_.dashpot_nm.col(i) = td;
    energy_.slider_n.col(i) = fs;
    energy_.slider_nm.col(i) = ts;
    if constexpr (has_rolling) energy_.rolling_slider_nm.col(i) = tr;
  }

  /// Springs' energy now, what the sliding springs gave up, and the moving walls' work over
  /// `wall_dt`: summed in pair order, so the account does not depend on the thread count.
  void energy_tally(double wall_dt)
    requires tracks_energy
  {
    const auto& ep = energy_.pairs;
    const auto& ew = energy_.walls;
    double stored = ep.stored_j.sum() + ew.stored_j.sum();
    double released = ep.released_j.sum() + ew.released_j.sum();
    double rolling_released = ep.rolling_released_j.sum() + ew.rolling_released_j.sum();
    double wall_work = 0.0, wall_dashpot = 0.0, wall_slider = 0.0;
    for (std::size_t q = 0; q < wp_.size(); ++q) {
      const auto qi = static_cast<Eigen::Index>(q);
      // a wall moving at v_w does work F . v_w on the particle; a dashpot or slider against it
      // dissipates -F . (v_particle - v_w): the v_w part is added here, the particle's in the kicks
      const Vec3& vw = walls[wp_.pairs[q].j].velocity_mps;
      wall_work += wall_force_.col(qi).dot(vw);
      wall_dashpot += ew.dashpot_n.col(qi).dot(vw);
      wall_slider += ew.slider_n.col(qi).dot(vw);
    }
    energy_.sums.elastic_j = stored;
    energy_.sums.friction_j += released + wall_dt * wall_slider;
    energy_.sums.rolling_j += rolling_released;
    energy_.sums.wall_work_j += wall_dt * wall_work;
    energy_.sums.dashpot_j += wall_dt * wall_dashpot;
  }

  /// Forces others add (a pipe, in add_forces) are what the force changes by across it.
  void energy_before_external()
    requires tracks_energy
  {
    energy_.external_n = particles.force_n;
    energy_.external_nm = particles.torque_nm;
    if (energy_.external_parts_used) zero_external_parts();
  }
  void zero_external_parts()
    requires tracks_energy
  {
    const auto n = static_cast<Eigen::Index>(particles.size());
    auto& x = energy_.external_parts;
    for (Mat3X* m : {&x.dashpot_n, &x.dashpot_nm, &x.slider_n, &x.slider_nm, &x.rolling_slider_nm}) m->setZero(3, n);
  }
  void energy_after_external()
    requires tracks_energy
  {
    energy_.external_n = particles.force_n - energy_.external_n;
    energy_.external_nm = particles.torque_nm - energy_.external_nm;
  }

  using Powers = Eigen::Matrix<double, 8, 1>;
  /// The powers of particle i's dashpot, slider, rolling slider, external and removed forces and
  /// torques at velocity v and spin w, then those of the external forces' dissipative parts (when
  /// another body reports them: WithParts).
  template <bool WithParts>
  PIPEDEM_INLINE Powers energy_powers(Eigen::Index i, const Vec3& v, const Vec3& w) const
    requires tracks_energy
  {
    const auto& e = energy_;
    Powers p;
    p[0] = e.dashpot_n.col(i).dot(v) + e.dashpot_nm.col(i).dot(w);
    p[1] = e.slider_n.col(i).dot(v) + e.slider_nm.col(i).dot(w);
    p[2] = 0.0;
    if constexpr (has_rolling) p[2] = e.rolling_slider_nm.col(i).dot(w);
    p[3] = e.external_n.col(i).dot(v) + e.external_nm.col(i).dot(w);
    p[4] = 0.0;
    if constexpr (integrator_changes_forces) p[4] = e.removed_n.col(i).dot(v) + e.removed_nm.col(i).dot(w);
    if constexpr (WithParts) {
      const auto& x = e.external_parts;
      p[5] = x.dashpot_n.col(i).dot(v) + x.dashpot_nm.col(i).dot(w);
      p[6] = x.slider_n.col(i).dot(v) + x.slider_nm.col(i).dot(w);
      p[7] = x.rolling_slider_nm.col(i).dot(w);
    } else {
      p[5] = p[6] = p[7] = 0.0;
    }
    return p;
  }

  /// Books `weight` times powers p: the dissipative forces' work is lost, the external forces' comes in.
  static void energy_book(EnergyBudget& b, double weight, const Powers& p) {
    b.dashpot_j -= weight * p[0];
    b.friction_j -= weight * p[1];
    b.rolling_j -= weight * p[2];
    b.external_work_j += weight * p[3];
    b.damping_j += weight * p[4];
    b.external_dashpot_work_j += weight * p[5];
    b.external_slider_work_j += weight * p[6];
    b.external_rolling_work_j += weight * p[7];
  }

  /// Books `weight` times the powers of the last evaluation's forces at the velocities
  /// velocity_of(i) gives (energy_budget.hpp: the calls make up the kick work). Summed in fixed
  /// blocks of particles, then over the blocks in order: the same bits for any thread count.
  template <class VelocityOf>
  void energy_kick_work(double weight, VelocityOf&& velocity_of)
    requires tracks_energy
  {
    constexpr Eigen::Index block = 256;
    const auto n = static_cast<Eigen::Index>(particles.size());
    const Eigen::Index blocks = (n + block - 1) / block;
    energy_.block_sums.resize(8, blocks);
    auto sum_blocks = [&]<bool WithParts>() {
#pragma omp parallel for schedule(static)
      for (Eigen::Index b = 0; b < blocks; ++b) {
        Powers sum = Powers::Zero();
        for (Eigen::Index i = b * block; i < std::min(n, (b + 1) * block); ++i) {
          const auto [v, w] = velocity_of(i);
          sum += energy_powers<WithParts>(i, v, w);
        }
        energy_.block_sums.col(b) = sum;
      }
    };
    if (energy_.external_parts_used) sum_blocks.template operator()<true>();
    else sum_blocks.template operator()<false>();
    Powers total = Powers::Zero();
    for (Eigen::Index b = 0; b < blocks; ++b) total += energy_.block_sums.col(b);
    energy_book(energy_.sums, weight, total);
  }

  bool prepared_ = false;
  std::vector<WallSpring> adopted_walls_;  ///< adopt_contact_springs' wall contacts, for the next prepare to match
  std::size_t prepared_size_ = 0;
  std::size_t steps_ = 0, rebuilds_ = 0;
  double time_s_ = 0.0;
  double setup_limit_s_ = 0.0;
  double wall_travel_m_ = 0.0;
  int threads_used_ = 1;
  std::vector<index_t> range_starts_;  ///< the force pass's ranges: thread t owns [range_starts_[t], range_starts_[t + 1])
  std::vector<double> work_;           ///< balance_thread_ranges' work per particle
  std::vector<double> share_;          ///< each range's share of that work (update_shares)
  struct alignas(64) BusyTime {        // one cache line each: the threads add to their own every step
    double s = 0.0;
  };
  std::vector<BusyTime> busy_s_;       ///< each thread's busy time in the step's passes since the last rebuild [s]
  VecX inv_mass_;
  Mat3X reference_;
  std::vector<Vec3> wall_reference_;
  contact_list_type pp_, wp_;
  std::vector<search::CandidatePair> candidates_;
  static constexpr index_t invalid_index = ~index_t{0};
  std::vector<index_t> order_, new_index_, index_of_id_;
  std::vector<std::uint32_t> start_, wall_count_;
  std::vector<contact::IndexPair> fresh_;
  std::vector<std::uint64_t> fresh_keys_;
  Mat3X pair_force_, pair_torque_, wall_force_, wall_torque_;  // pair_torque_: 2q on i, 2q+1 on j
  [[no_unique_address]] typename detail::energy_of<tracks_energy>::scratch energy_{};
};

}  // namespace pipedem::dem
