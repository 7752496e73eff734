#pragma once
/// \file
/// \brief Concepts for the contact slots (law, rolling resistance, cohesion), each with a checker
/// whose messages name the missing member.
#include <concepts>

#include "pipedem/contact/contact_point.hpp"
#include "pipedem/contact/frictional_force.hpp"
#include "pipedem/core/none.hpp"

namespace pipedem::contact {

template <class L>
concept ContactLaw = requires(L& law, const L& cl, const ContactPoint& c, double x) {
  law.prepare();
  { cl.coefficients(c) } -> std::same_as<Coefficients>;
  { cl.min_normal_force_n() } -> std::convertible_to<double>;
  { cl.time_step_coefficients(x, x, x, x) } -> std::same_as<Coefficients>;
};

/// Call in a static_assert to see which member a would-be contact law lacks.
template <class L>
constexpr bool check_contact_law() {
  static_assert(requires(L& l) { l.prepare(); }, "ContactLaw needs void prepare() (validate, precompute)");
  static_assert(requires(const L& l, const ContactPoint& c) {
    { l.coefficients(c) } -> std::same_as<Coefficients>;
  }, "ContactLaw needs Coefficients coefficients(const ContactPoint&) const");
  static_assert(requires(const L& l) {
    { l.min_normal_force_n() } -> std::convertible_to<double>;
  }, "ContactLaw needs double min_normal_force_n() const (0 = no tension, -inf = ends at zero overlap)");
  static_assert(requires(const L& l, double x) {
    { l.time_step_coefficients(x, x, x, x) } -> std::same_as<Coefficients>;
  }, "ContactLaw needs Coefficients time_step_coefficients(r_i_m, r_j_m, inv_m_i, inv_m_j) const");
  return true;
}

template <class R>
concept RollingResistance = is_none_v<R> || requires(R& r, const R& cr, const ContactPoint& c, const Coefficients& k,
                                                     typename R::history_type& h, double x) {
  r.prepare();
  { cr.moment(c, k, x, h, x) } -> std::same_as<Vec3>;
  { cr.stiffness(k, x, x) } -> std::convertible_to<double>;
  { cr.damping() } -> std::convertible_to<double>;
};

template <class R>
constexpr bool check_rolling_resistance() {
  if constexpr (!is_none_v<R>) {
    static_assert(requires { typename R::history_type; }, "RollingResistance needs a nested history_type");
    static_assert(requires(R& r) { r.prepare(); }, "RollingResistance needs void prepare()");
    static_assert(requires(const R& r, const ContactPoint& c, const Coefficients& k, typename R::history_type& h,
                           double x) {
      { r.moment(c, k, x, h, x) } -> std::same_as<Vec3>;
    }, "RollingResistance needs Vec3 moment(const ContactPoint&, const Coefficients&, normal_n, history_type&, dt_s) const");
    static_assert(requires(const R& r, const Coefficients& k, double x) {
      { r.stiffness(k, x, x) } -> std::convertible_to<double>;
    }, "RollingResistance needs double stiffness(const Coefficients&, r_i_m, r_j_m) const (for the time step)");
    static_assert(requires(const R& r) {
      { r.damping() } -> std::convertible_to<double>;
    }, "RollingResistance needs double damping() const [N m s/rad]");
  }
  return true;
}

template <class C>
concept Cohesion = is_none_v<C> || requires(C& co, const C& cc, const ContactPoint& c,
                                            const typename C::history_type& h) {
  co.prepare();
  { cc.limits(c, h) } -> std::same_as<BondLimits>;
  { cc.bond_new_contacts } -> std::convertible_to<bool>;
  requires requires(typename C::history_type& m) { m.bonded = true; m.broken = true; };
};

template <class C>
constexpr bool check_cohesion() {
  if constexpr (!is_none_v<C>) {
    static_assert(requires { typename C::history_type; }, "Cohesion needs a nested history_type");
    static_assert(requires(typename C::history_type& h) { h.bonded = true; h.broken = true; },
                  "Cohesion::history_type needs bool members bonded and broken");
    static_assert(requires(const C& c, const ContactPoint& p, const typename C::history_type& h) {
      { c.limits(p, h) } -> std::same_as<BondLimits>;
    }, "Cohesion needs BondLimits limits(const ContactPoint&, const history_type&) const");
    static_assert(requires(const C& c) { { c.bond_new_contacts } -> std::convertible_to<bool>; },
                  "Cohesion needs a bool member bond_new_contacts");
  }
  return true;
}

}  // namespace pipedem::contact
