#pragma once
/// \file
/// \brief Sphere-pipe contacts: candidates from a grid of the particles near the pipe, one contact
/// per sphere and pipe feature (an element's side, or a joint on the outer side of a bend), the
/// particle laws with the pipe surface's own parameters, histories by (particle id, element), and
/// the consistent nodal loads on the pipe. Forces on particles are added per particle, loads on the
/// pipe per element then per node, both in a fixed order: the same bits for any thread count.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "pipedem/contact/concepts.hpp"
#include "pipedem/contact/frictional_force.hpp"
#include "pipedem/contact/rolling_resistance.hpp"
#include "pipedem/core/errors.hpp"
#include "pipedem/core/none.hpp"
#include "pipedem/coupling/load_transfer.hpp"
#include "pipedem/coupling/pipe_spring.hpp"
#include "pipedem/coupling/pipe_state.hpp"
#include "pipedem/dem/contact_springs.hpp"
#include "pipedem/dem/energy_budget.hpp"
#include "pipedem/dem/particle_set.hpp"
#include "pipedem/integrate/critical_time_step.hpp"

namespace pipedem::coupling {

namespace detail {
template <class R>
struct rolling_history {
  using type = typename R::history_type;
};
template <>
struct rolling_history<none> {
  struct type {};
};

/// What an energy-tracking contact keeps of its last evaluation: the dissipative parts of the force
/// and torques on the particle and of the loads on the pipe's nodes, its shear springs' energy
/// (given up if it ends), what its sliders gave up.
struct ContactEnergyParts {
  Vec3 dashpot_n = Vec3::Zero(), dashpot_nm = Vec3::Zero(), slider_n = Vec3::Zero(), slider_nm = Vec3::Zero(),
       rolling_slider_nm = Vec3::Zero();
  beam::Vec12 dashpot_load = beam::Vec12::Zero(), slider_load = beam::Vec12::Zero(), rolling_load = beam::Vec12::Zero();
  double tangential_j = 0.0, rolling_j = 0.0, released_j = 0.0, rolling_released_j = 0.0;
  contact::SliderMemory tangential, rolling;  ///< the sliders' account across sticking and sliding (frictional_force.hpp)
};
struct no_energy_parts {};
}  // namespace detail

/// \brief The dissipative side of the last evaluation of the pipe contacts (an energy-tracking
/// soil): nodal loads (6 per node, global) of the dashpots, sliders and rolling sliders on the pipe,
/// and the spring energy the sliders gave up, or that contacts ending dropped [J].
struct PipeContactEnergyParts {
  Eigen::VectorXd dashpot_load, slider_load, rolling_load;
  double released_j = 0.0, rolling_released_j = 0.0;
};

/// \brief The contacts between the particles and one pipe. `Law` and `Rolling` are the soil's
/// policies; `law` and `rolling` here carry the pipe surface's parameters (e.g. mu = tan(f phi),
/// paper 002 eq. 5; a pipe-soil friction angle of 30 deg in paper 004). `Energy` is the soil's
/// Energy slot: with dem::TrackEnergy each contact also splits its forces for the energy account.
template <contact::ContactLaw Law, class Rolling = none, class Energy = none>
class PipeContacts {
 public:
  static constexpr bool has_rolling = !is_none_v<Rolling>;
  static constexpr bool tracks_energy = !is_none_v<Energy>;
  /// The pipe's radius as the rolling laws see it: a flat wall's, so that their lever is the grain's
  /// radius. (r + R) / 2 would make a grain roll harder on a pipe the larger it is, without bound;
  /// Yade's facets, which paper 004's pipe is made of, cap the moment at eta_r r F_N the same way
  /// (its facet-sphere geometry takes radii 2 r and r, the cap the smaller; Smilauer et al. 2015).
  static constexpr double rolling_partner_radius_m = std::numeric_limits<double>::infinity();
  struct History {
    Vec3 spring_m = Vec3::Zero();
    [[no_unique_address]] typename detail::rolling_history<Rolling>::type rolling{};
  };
  /// One candidate pair and what it did in the last evaluation.
  struct Contact {
    id_t particle_id;
    index_t particle;
    std::uint32_t element;
    History history{};
    bool touching = false;  ///< counted in the last evaluation
    double normal_force_n = 0.0;
    Vec3 force_on_particle_n = Vec3::Zero();
    Vec3 torque_on_particle_nm = Vec3::Zero();
    double s = 0.0;  ///< where along the element it acts
    beam::Vec12 nodal_load = beam::Vec12::Zero();  ///< on the element's nodes (forces, moments), global
    double stored_j = 0.0;       ///< energy in its springs (normal, tangential, rolling) after the last evaluation
    bool counts_now = false;     ///< scratch of the evaluation
    Vec3 gap_vector_m = Vec3::Zero();
    [[no_unique_address]] std::conditional_t<tracks_energy, detail::ContactEnergyParts, detail::no_energy_parts> energy{};
  };

  Law law{};
  [[no_unique_address]] Rolling rolling{};

  void prepare() {
    law.prepare();
    if constexpr (has_rolling) rolling.prepare();
  }

  /// \brief Rebuild the candidates: every (particle, element) pair whose gap is below `skin_m`,
  /// keeping the histories of pairs that survive (matched by particle id and element).
  void rebuild(const dem::ParticleSet& p, const PipeState& pipe, double skin_m) {
    if (pipe.elements.empty()) return;
    fresh_.clear();
    // an element's surface lies within its bow of the cylinder around its chord
    double most_bow = 0.0;
    for (std::size_t e = 0; e < pipe.elements.size(); ++e)
      most_bow = std::max(most_bow, pipe.bow_bound_m(e, pipe.node_position_m.col(pipe.elements[e][0]), pipe.node_position_m.col(pipe.elements[e][1])));
    const double reach = pipe.radius_m + skin_m + most_bow;
    // the particles near the pipe, binned in cells of the largest reach
    Vec3 lo = pipe.node_position_m.rowwise().minCoeff(), hi = pipe.node_position_m.rowwise().maxCoeff();
    const double rmax = p.size() ? p.radius_m.maxCoeff() : 0.0;
    lo.array() -= reach + rmax;
    hi.array() += reach + rmax;
    near_.clear();
    for (index_t i = 0; i < p.size(); ++i) {
      const Vec3 x = p.position_m.col(i);
      if ((x.array() >= lo.array()).all() && (x.array() <= hi.array()).all()) near_.push_back(i);
    }
    if (near_.empty()) return finish_rebuild(p);
    const double cell = std::max(2.0 * (reach + rmax), 1e-12);
    Eigen::Array3i dims;
    for (int k = 0; k < 3; ++k) dims[k] = std::max(1, std::min(1 << 20, static_cast<int>(std::ceil((hi[k] - lo[k]) / cell))));
    auto cell_of = [&](const Vec3& x) {
      Eigen::Array3i c;
      for (int k = 0; k < 3; ++k) c[k] = std::clamp(static_cast<int>((x[k] - lo[k]) / cell), 0, dims[k] - 1);
      return c;
    };
    auto flat = [&](const Eigen::Array3i& c) { return static_cast<std::size_t>(c[0] + dims[0] * (c[1] + static_cast<std::size_t>(dims[1]) * c[2])); };
    // the near particles sorted by cell; each element looks up the cells around it
    cells_.clear();
    for (const auto i : near_) cells_.push_back({flat(cell_of(p.position_m.col(i))), i});
    std::sort(cells_.begin(), cells_.end(), [](const auto& a, const auto& b) { return a.first != b.first ? a.first < b.first : a.second < b.second; });
    for (std::uint32_t e = 0; e < pipe.elements.size(); ++e) {
      const Vec3 a = pipe.node_position_m.col(pipe.elements[e][0]), b = pipe.node_position_m.col(pipe.elements[e][1]);
      const Eigen::Array3i c0 = cell_of(a.cwiseMin(b).array() - (reach + rmax)), c1 = cell_of(a.cwiseMax(b).array() + (reach + rmax));
      for (int z = c0[2]; z <= c1[2]; ++z)
        for (int y = c0[1]; y <= c1[1]; ++y)
          for (int x = c0[0]; x <= c1[0]; ++x) {
            const std::size_t f = flat({x, y, z});
            auto it = std::lower_bound(cells_.begin(), cells_.end(), std::pair<std::size_t, index_t>{f, 0});
            for (; it != cells_.end() && it->first == f; ++it) {
              const index_t i = it->second;
              const double gap = reach + p.radius_m[i];
              if (project(p.position_m.col(i), a, b).distance_sq_m2 <= gap * gap) fresh_.push_back({p.id[i], i, e});
            }
          }
    }
    finish_rebuild(p);
  }

  /// \brief Evaluate every contact at the pipe state `pipe` and add its force and torque to the
  /// particles' force_n and torque_nm (after the soil's gather). Returns the nodal loads on the pipe
  /// in `node_load` (6 per node, global). Tracking energy, `parts` (the soil's
  /// external_force_parts()) receives the dissipative parts on each particle, and energy_parts()
  /// those on the pipe.
  void add_forces(dem::ParticleSet& p, const PipeState& pipe, double dt, Eigen::VectorXd& node_load,
                  dem::ExternalForceParts* parts = nullptr) {
    const auto groups = static_cast<std::int64_t>(group_start_.size()) - 1;
    const double min_fn = law.min_normal_force_n();
#pragma omp parallel for schedule(static)
    for (std::int64_t g = 0; g < groups; ++g) evaluate_group(static_cast<std::size_t>(g), p, pipe, dt, min_fn, parts);
    to_nodes(pipe, node_load, [](const Contact& c) -> const beam::Vec12& { return c.nodal_load; });
    if constexpr (tracks_energy) {
      to_nodes(pipe, energy_parts_.dashpot_load, [](const Contact& c) -> const beam::Vec12& { return c.energy.dashpot_load; });
      to_nodes(pipe, energy_parts_.slider_load, [](const Contact& c) -> const beam::Vec12& { return c.energy.slider_load; });
      to_nodes(pipe, energy_parts_.rolling_load, [](const Contact& c) -> const beam::Vec12& { return c.energy.rolling_load; });
      energy_parts_.released_j = energy_parts_.rolling_released_j = 0.0;
      for (const auto& c : list_) {
        energy_parts_.released_j += c.energy.released_j;
        energy_parts_.rolling_released_j += c.energy.rolling_released_j;
      }
    }
  }

  /// The dissipative side of the last evaluation on the pipe (energy-tracking only).
  const PipeContactEnergyParts& energy_parts() const
    requires tracks_energy
  {
    return energy_parts_;
  }

  const std::vector<Contact>& contacts() const { return list_; }

  /// The springs of the contacts touching at the last evaluation that hold any, by particle id and
  /// element (a bed's, for PipeStart: the pipe contacts as dem::Soil::contact_springs() the grains').
  std::vector<PipeSpring> springs() const {
    std::vector<PipeSpring> out;
    for (const auto& c : list_) {
      if (c.touching && dem::holds_springs(c.history))
        out.push_back({c.particle_id, c.element, c.history.spring_m, dem::rolling_angle_of(c.history)});
    }
    return out;
  }

  /// \brief Start from `springs` (another scene's springs(), over the same particle ids and pipe
  /// elements): the pairs that are candidates at the next rebuild keep them, as touching, instead of
  /// starting from zero. The rolling angles are left out without a rolling model; the energy
  /// account's memory is not carried. Throws input_error on a pair given twice or an element
  /// outside [0, `elements`).
  void adopt_springs(const std::vector<PipeSpring>& springs, std::size_t elements) {
    list_.clear();
    for (const PipeSpring& s : springs) {
      if (s.element >= elements) throw input_error("pipe contact spring element", static_cast<double>(s.element), "[0, " + std::to_string(elements) + "), the pipe's elements");
      if (!s.spring_m.allFinite() || !s.rolling_rad.allFinite()) throw input_error("pipe contact spring", "not finite", "finite springs");
      Contact c{s.particle, ~index_t{0}, s.element};  // its index is found at the rebuild
      c.history.spring_m = s.spring_m;
      dem::set_rolling_angle(c.history, s.rolling_rad);
      c.touching = true;  // so that it does not take a neighbour's spring as a contact just reached
      list_.push_back(c);
    }
    std::sort(list_.begin(), list_.end(), [](const Contact& a, const Contact& b) {
      return a.particle_id != b.particle_id ? a.particle_id < b.particle_id : a.element < b.element;
    });
    for (std::size_t k = 1; k < list_.size(); ++k)
      if (list_[k].particle_id == list_[k - 1].particle_id && list_[k].element == list_[k - 1].element)
        throw input_error("pipe contact springs (particle " + std::to_string(list_[k].particle_id) + ", element " + std::to_string(list_[k].element) + ")",
                          "given twice", "one spring per particle and element");
    // nothing is evaluated before the rebuild merges them with the candidates
    group_start_.assign(1, 0);
    by_element_start_.assign(elements + 1, 0);
    by_element_.clear();
  }
  /// The contacts with their histories and the particles binned near the pipe, for checkpoints.
  template <class Archive>
  void state(Archive& ar) {
    ar(list_, near_, cells_, group_start_, by_element_start_, by_element_, element_load_, element_count_hint_);
  }
  /// Energy in the springs of every pipe contact now [J], summed in list order.
  double stored_energy_j() const {
    double e = 0.0;
    for (const auto& c : list_) e += c.stored_j;
    return e;
  }
  std::size_t touching() const {
    std::size_t n = 0;
    for (const auto& c : list_) n += c.touching;
    return n;
  }

  /// \brief The stable step of a particle with `contacts` pipe contacts (the pipe as an immovable
  /// body, the law's set-up coefficients), the smallest over the particles [s].
  double time_step_limit_s(const dem::ParticleSet& p, double pipe_radius_m, double contacts) const {
    double best = std::numeric_limits<double>::infinity();
    std::vector<integrate::ContactModes> modes;
    for (index_t i = 0; i < p.size(); ++i) {
      const double r = p.radius_m[i], m = p.mass_kg[i];
      const contact::Coefficients k = law.time_step_coefficients(r, pipe_radius_m, 1.0 / m, 0.0);
      integrate::ContactModes md;
      md.kn = k.kn_tangent;
      md.cn = k.cn;
      md.kt = k.kt;
      md.ct = k.ct;
      if constexpr (has_rolling) {
        md.kr = rolling.stiffness(k, r, rolling_partner_radius_m);
        md.cr = rolling.damping();
      }
      md.radius_other = pipe_radius_m;
      modes.assign(static_cast<std::size_t>(std::ceil(contacts)), md);
      best = std::min(best, integrate::particle_limits(m, p.inertia_kgm2[i], r, modes).min());
    }
    return best;
  }

 private:
  struct Fresh {
    id_t particle_id;
    index_t particle;
    std::uint32_t element;
  };

  void finish_rebuild(const dem::ParticleSet& p) {
    std::sort(fresh_.begin(), fresh_.end(), [](const Fresh& a, const Fresh& b) {
      return a.particle_id != b.particle_id ? a.particle_id < b.particle_id : a.element < b.element;
    });
    // merge with the old list (sorted the same way) to keep histories; the scratch list keeps its
    // capacity across rebuilds (a contact is a few hundred bytes: no fresh pages each time)
    std::vector<Contact>& next = next_;
    next.clear();
    next.reserve(fresh_.size());
    std::size_t o = 0;
    for (const auto& f : fresh_) {
      while (o < list_.size() && (list_[o].particle_id < f.particle_id ||
                                  (list_[o].particle_id == f.particle_id && list_[o].element < f.element)))
        ++o;
      Contact c{f.particle_id, f.particle, f.element};
      if (o < list_.size() && list_[o].particle_id == f.particle_id && list_[o].element == f.element) {
        c.history = list_[o].history;
        c.touching = list_[o].touching;
        c.stored_j = list_[o].stored_j;
        c.energy = list_[o].energy;
      }
      next.push_back(c);
    }
    list_.swap(next);
    next.clear();
    group_start_.clear();
    for (std::uint32_t k = 0; k < list_.size(); ++k)
      if (k == 0 || list_[k].particle_id != list_[k - 1].particle_id) group_start_.push_back(k);
    group_start_.push_back(static_cast<std::uint32_t>(list_.size()));
    // contacts by element, in list order
    std::uint32_t elements = 0;
    for (const auto& c : list_) elements = std::max(elements, c.element + 1);
    by_element_start_.assign(std::max<std::size_t>(elements, element_count_hint_) + 1, 0);
    for (const auto& c : list_) ++by_element_start_[c.element + 1];
    for (std::size_t e = 1; e < by_element_start_.size(); ++e) by_element_start_[e] += by_element_start_[e - 1];
    by_element_.resize(list_.size());
    std::vector<std::uint32_t> fill(by_element_start_.begin(), by_element_start_.end() - 1);
    for (std::uint32_t k = 0; k < list_.size(); ++k) by_element_[fill[list_[k].element]++] = k;
    (void)p;
  }

 public:
  /// The number of pipe elements (so the per-element table covers elements without candidates).
  void set_elements(std::size_t n) { element_count_hint_ = n; }

 private:
  /// \brief All candidates of one particle, in element order. A candidate counts if the sphere's
  /// centre projects inside its element (0 <= s < 1; s <= 1 for the last), or beyond an end that
  /// is a free pipe end, or beyond a joint where it also projects beyond the neighbour's near end
  /// (the outer side of a bend; the lower element takes it). Then a sphere rolling over a joint
  /// passes from one element to the joint to the next without a gap or a double count, and the
  /// tangential spring follows it across. On the inner side of a bend, where the centre projects
  /// inside both elements, the nearer one takes the contact.
  void evaluate_group(std::size_t g, dem::ParticleSet& p, const PipeState& pipe, double dt, double min_fn, dem::ExternalForceParts* parts) {
    const std::uint32_t begin = group_start_[g], end = group_start_[g + 1];
    const index_t i = list_[begin].particle;
    const Vec3 x = p.position_m.col(i);
    const double ri = p.radius_m[i], rp = pipe.radius_m;
    // pass 1: which features count now
    for (std::uint32_t k = begin; k < end; ++k) {
      Contact& c = list_[k];
      const auto& el = pipe.elements[c.element];
      const double s = project(x, pipe.node_position_m.col(el[0]), pipe.node_position_m.col(el[1])).s;
      const bool before = c.element > 0 && shares_node(pipe, c.element - 1, c.element);
      const bool after = shares_node(pipe, c.element, c.element + 1);
      bool counts;
      if (s < 0.0) counts = !before;                       // a free start: the end cap; else the joint is the lower element's
      else if (s < 1.0 || (s == 1.0 && !after)) counts = true;  // the side of the cylinder
      else if (!after) counts = true;                       // a free end: the end cap
      else {
        const auto& next = pipe.elements[c.element + 1];
        counts = project(x, pipe.node_position_m.col(next[0]), pipe.node_position_m.col(next[1])).s < 0.0;  // outer side of a bend
      }
      const double sc = std::clamp(s, 0.0, 1.0);
      const Vec3 a = pipe.node_position_m.col(el[0]), b = pipe.node_position_m.col(el[1]);
      c.s = sc;
      c.gap_vector_m = x - (a + sc * (b - a)) - pipe.bow_m(c.element, a, b, sc);
      c.counts_now = counts && ri + rp - c.gap_vector_m.norm() > 0.0;
    }
    // on the inner side of a bend (or exactly at a straight joint) the centre projects inside both
    // neighbours: the nearer takes the contact (the lower on a tie), so the joint never counts twice
    for (std::uint32_t k = begin; k + 1 < end; ++k) {
      Contact &c = list_[k], &d = list_[k + 1];
      if (c.counts_now && d.counts_now && d.element == c.element + 1 && shares_node(pipe, c.element, d.element)) {
        if (d.gap_vector_m.squaredNorm() < c.gap_vector_m.squaredNorm()) c.counts_now = false;
        else d.counts_now = false;
      }
    }
    // a feature the sphere just reached takes the tangential history of the neighbour it just left
    for (std::uint32_t k = begin; k < end; ++k) {
      Contact& c = list_[k];
      if (!c.counts_now || c.touching) continue;
      for (std::uint32_t m = begin; m < end; ++m)
        if (m != k && list_[m].touching && !list_[m].counts_now &&
            (list_[m].element + 1 == c.element || c.element + 1 == list_[m].element)) {
          c.history = list_[m].history;
          if constexpr (tracks_energy) {  // the spring goes on here: the old contact gives up nothing
            c.energy.tangential_j = std::exchange(list_[m].energy.tangential_j, 0.0);
            c.energy.rolling_j = std::exchange(list_[m].energy.rolling_j, 0.0);
            c.energy.tangential = std::exchange(list_[m].energy.tangential, contact::SliderMemory{});
            c.energy.rolling = std::exchange(list_[m].energy.rolling, contact::SliderMemory{});
          }
          break;
        }
    }
    // pass 2: forces
    Vec3 f_total = Vec3::Zero(), t_total = Vec3::Zero();
    [[maybe_unused]] Vec3 fd_total = Vec3::Zero(), td_total = Vec3::Zero(), fs_total = Vec3::Zero(), ts_total = Vec3::Zero(),
                          tr_total = Vec3::Zero();
    for (std::uint32_t k = begin; k < end; ++k) {
      Contact& c = list_[k];
      c.touching = c.counts_now;
      if (!c.counts_now) {
        if constexpr (tracks_energy) {  // an ending contact drops its shear springs' energy, to the sliders
          const double tangential = contact::released_at_end_j(c.energy.tangential_j, c.energy.tangential),
                       rolling_j = contact::released_at_end_j(c.energy.rolling_j, c.energy.rolling);
          c.energy = detail::ContactEnergyParts{};
          c.energy.released_j = tangential;
          c.energy.rolling_released_j = rolling_j;
        }
        c.history = History{};
        c.stored_j = 0.0;
        c.normal_force_n = 0.0;
        c.force_on_particle_n.setZero();
        c.torque_on_particle_nm.setZero();
        continue;
      }
      const auto& el = pipe.elements[c.element];
      const Vec3 a = pipe.node_position_m.col(el[0]), b = pipe.node_position_m.col(el[1]);
      const double dist = c.gap_vector_m.norm(), overlap = ri + rp - dist;
      const Vec3 n = c.gap_vector_m / dist;
      const double li = ri - 0.5 * overlap, lp = rp - 0.5 * overlap;
      // the pipe takes -F at the chord point with the moment of its lever from there: the bow out to
      // the centreline, then lp n to the contact point (so the moments balance exactly)
      const Vec3 bow = x - (a + c.s * (b - a)) - c.gap_vector_m;
      const PointInterpolation shape = point_interpolation(a, b, c.s);
      beam::Vec12 qdot;
      qdot << pipe.node_velocity_mps.col(el[0]), pipe.node_spin_radps.col(el[0]), pipe.node_velocity_mps.col(el[1]),
          pipe.node_spin_radps.col(el[1]);
      const Vec3 v_axis = shape.force * qdot, w_axis = shape.moment * qdot;
      const Vec3 wi = p.spin_radps.col(i);
      const Vec3 v = p.velocity_mps.col(i) - li * wi.cross(n) - (v_axis + lp * w_axis.cross(n));
      const contact::ContactPoint cp{n, overlap, v, wi - w_axis, ri, rp, 1.0 / p.mass_kg[i], 0.0};
      const contact::Coefficients kc = law.coefficients(cp);
      contact::ForceResult r;
      if constexpr (tracks_energy) r = contact::frictional_force<true>(kc, min_fn, cp, c.history.spring_m, dt, contact::BondLimits{}, c.energy.tangential);
      else r = contact::frictional_force<false>(kc, min_fn, cp, c.history.spring_m, dt, contact::BondLimits{});
      Vec3 ti = -li * n.cross(r.tangential_n), mp = -lp * n.cross(r.tangential_n) - bow.cross(r.force_on_i_n);
      c.stored_j = contact::normal_spring_energy_j(kc, overlap) + 0.5 * kc.kt * c.history.spring_m.squaredNorm();
      [[maybe_unused]] contact::RollingParts rolled{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0.0, 0.0};
      if constexpr (has_rolling) {
        contact::ContactPoint on_wall = cp;
        on_wall.radius_j_m = rolling_partner_radius_m;
        if constexpr (tracks_energy) rolled = contact::rolling_parts(rolling, on_wall, kc, r.normal_n, c.history.rolling, dt, c.energy.rolling);
        else rolled.moment_nm = rolling.moment(on_wall, kc, r.normal_n, c.history.rolling, dt);
        const Vec3& m = rolled.moment_nm;
        ti += m;
        mp -= m;
        if constexpr (requires { c.history.rolling.angle_rad; })
          c.stored_j += 0.5 * rolling.stiffness(kc, ri, on_wall.radius_j_m) * c.history.rolling.angle_rad.squaredNorm();
      }
      if constexpr (tracks_energy) {
        // the same split as the soil's pairs: on the particle, and (opposite, at the axis) on the pipe
        auto& e = c.energy;
        const Vec3 nd = n.cross(r.dashpot_n), ns = n.cross(r.slider_n);
        e.dashpot_n = r.dashpot_n;
        e.dashpot_nm = -li * nd + rolled.dashpot_nm;
        e.slider_n = r.slider_n;
        e.slider_nm = -li * ns;
        e.rolling_slider_nm = rolled.slider_nm;
        e.dashpot_load = shape.force.transpose() * (-r.dashpot_n) +
                         shape.moment.transpose() * (-lp * nd - bow.cross(r.dashpot_n) - rolled.dashpot_nm);
        e.slider_load = shape.force.transpose() * (-r.slider_n) + shape.moment.transpose() * (-lp * ns - bow.cross(r.slider_n));
        e.rolling_load = shape.moment.transpose() * (-rolled.slider_nm);
        e.tangential_j = 0.5 * kc.kt * c.history.spring_m.squaredNorm();
        e.rolling_j = rolled.stored_j;
        e.released_j = r.released_j;
        e.rolling_released_j = rolled.released_j;
        fd_total += e.dashpot_n;
        td_total += e.dashpot_nm;
        fs_total += e.slider_n;
        ts_total += e.slider_nm;
        tr_total += e.rolling_slider_nm;
      }
      c.normal_force_n = r.normal_n;
      c.force_on_particle_n = r.force_on_i_n;
      c.torque_on_particle_nm = ti;
      // on the pipe: -F at the axis point and the moment mp about it
      c.nodal_load = shape.force.transpose() * (-r.force_on_i_n) + shape.moment.transpose() * mp;
      f_total += r.force_on_i_n;
      t_total += ti;
    }
    p.force_n.col(i) += f_total;
    p.torque_nm.col(i) += t_total;
    if constexpr (tracks_energy) {
      parts->dashpot_n.col(i) += fd_total;
      parts->dashpot_nm.col(i) += td_total;
      parts->slider_n.col(i) += fs_total;
      parts->slider_nm.col(i) += ts_total;
      parts->rolling_slider_nm.col(i) += tr_total;
    }
  }

  /// The contacts' nodal loads `of(contact)` summed per element in contact order, then per node
  /// (start of element e, end of element e - 1): the same bits for any thread count.
  template <class Of>
  void to_nodes(const PipeState& pipe, Eigen::VectorXd& node_load, Of&& of) {
    const auto ne = static_cast<std::int64_t>(pipe.elements.size());
    element_load_.resize(static_cast<std::size_t>(ne));
#pragma omp parallel for schedule(static)
    for (std::int64_t e = 0; e < ne; ++e) {
      beam::Vec12 sum = beam::Vec12::Zero();
      for (std::uint32_t k = by_element_start_[static_cast<std::size_t>(e)]; k < by_element_start_[static_cast<std::size_t>(e) + 1]; ++k) {
        const auto& c = list_[by_element_[k]];
        if (c.touching) sum += of(c);
      }
      element_load_[static_cast<std::size_t>(e)] = sum;
    }
    node_load.setZero(static_cast<Eigen::Index>(6 * pipe.nodes()));
    for (std::size_t e = 0; e < pipe.elements.size(); ++e)
      for (int n = 0; n < 2; ++n)
        node_load.segment<6>(6 * static_cast<Eigen::Index>(pipe.elements[e][static_cast<std::size_t>(n)])) += element_load_[e].segment<6>(6 * n);
  }

  static bool shares_node(const PipeState& pipe, std::size_t e1, std::size_t e2) {
    if (e2 >= pipe.elements.size()) return false;
    return pipe.elements[e1][1] == pipe.elements[e2][0];
  }

  std::vector<Contact> list_, next_;  // next_: scratch of the merge
  std::vector<Fresh> fresh_;
  std::vector<index_t> near_;
  std::vector<std::pair<std::size_t, index_t>> cells_;
  std::vector<std::uint32_t> group_start_{0}, by_element_start_{0}, by_element_;
  std::vector<beam::Vec12> element_load_;
  std::size_t element_count_hint_ = 0;
  [[no_unique_address]] std::conditional_t<tracks_energy, PipeContactEnergyParts, detail::no_energy_parts> energy_parts_{};
};

}  // namespace pipedem::coupling
