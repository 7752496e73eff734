#pragma once
/// \file
/// \brief All pairs tested: O(N^2), the reference every other search is checked against.
#include <vector>

#include "pipedem/search/concepts.hpp"

namespace pipedem::search {

/// \brief Tests every pair. For checking and for small scenes only.
struct BruteForce {
  double skin = 0.0;  ///< [m]
  double skin_m() const { return skin; }

  void find_pairs(const dem::ParticleSet& p, const SearchDomain& d, double margin_m,
                  std::vector<CandidatePair>& out) const {
    out.clear();
    const auto n = static_cast<index_t>(p.size());
    for (index_t i = 0; i < n; ++i)
      for (index_t j = i + 1; j < n; ++j) {
        const double cut = p.radius_m[i] + p.radius_m[j] + margin_m;
        if (d.separation(p.position_m.col(i), p.position_m.col(j)).squaredNorm() < cut * cut) out.push_back({i, j});
      }
  }
};

}  // namespace pipedem::search
