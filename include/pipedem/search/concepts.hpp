#pragma once
/// \file
/// \brief The one interface of every contact search.
#include <concepts>
#include <vector>

#include "pipedem/dem/particle_set.hpp"
#include "pipedem/search/search_domain.hpp"

namespace pipedem::search {

/// \brief find_pairs writes every pair i < j with |x_i - x_j| < r_i + r_j + margin_m (minimum
/// image on a periodic axis), exactly those, each once, in any order (sort_pairs gives a canonical
/// one; the soil orders them itself). skin_m() is the margin the soil
/// asks for: the list is rebuilt when some particle has moved more than half of it (0: every step).
template <class S>
concept ContactSearch = requires(S& s, const S& cs, const dem::ParticleSet& p, const SearchDomain& d,
                                 std::vector<CandidatePair>& out) {
  s.find_pairs(p, d, 0.0, out);
  { cs.skin_m() } -> std::convertible_to<double>;
};

template <class S>
constexpr bool check_contact_search() {
  static_assert(requires(S& s, const dem::ParticleSet& p, const SearchDomain& d, std::vector<CandidatePair>& out) {
    s.find_pairs(p, d, 0.0, out);
  }, "ContactSearch needs void find_pairs(const ParticleSet&, const SearchDomain&, margin_m, std::vector<CandidatePair>&)");
  static_assert(requires(const S& s) { { s.skin_m() } -> std::convertible_to<double>; },
                "ContactSearch needs double skin_m() const (the Verlet skin; 0 = rebuild every step)");
  return true;
}

/// Sort pairs by (i, j), so that the results of two searches compare equal.
inline void sort_pairs(std::vector<CandidatePair>& out) {
  std::sort(out.begin(), out.end(), [](const CandidatePair& a, const CandidatePair& b) {
    return a.i != b.i ? a.i < b.i : a.j < b.j;
  });
}

}  // namespace pipedem::search
