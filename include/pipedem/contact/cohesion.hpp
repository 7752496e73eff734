#pragma once
/// \file
/// \brief Cohesive bonds: normal and shear adhesion that break when exceeded (the model of Yade's
/// CohFrictPhys, Smilauer et al. 2015), for paper 003's silty sand.
#include <algorithm>

#include "pipedem/contact/frictional_force.hpp"
#include "pipedem/core/errors.hpp"

namespace pipedem::contact {

/// \brief A bond carries a tensile normal force up to normal_strength_pa * min(r_i, r_j)^2 and adds
/// shear_strength_pa * min(r_i, r_j)^2 to the Coulomb limit. Exceeding either breaks it for good
/// (until the two bodies separate and touch again). Bonds form on the contacts present when
/// Soil::bond_contacts() is called and, if bond_new_contacts, on every new contact.
struct CohesiveBond {
  double normal_strength_pa = 0.0;  ///< [Pa]
  double shear_strength_pa = 0.0;   ///< [Pa]
  bool bond_new_contacts = false;

  struct history_type {
    bool bonded = false;
    bool broken = false;  ///< broken while still touching: no re-bonding until separation
  };

  void validate() const {
    check::non_negative("cohesive_bond.normal_strength_pa", normal_strength_pa);
    check::non_negative("cohesive_bond.shear_strength_pa", shear_strength_pa);
  }
  void prepare() { validate(); }

  BondLimits limits(const ContactPoint& c, const history_type& h) const {
    if (!h.bonded) return {};
    const double r = std::min(c.radius_i_m, c.radius_j_m);
    return {normal_strength_pa * r * r, shear_strength_pa * r * r};
  }
};

}  // namespace pipedem::contact
