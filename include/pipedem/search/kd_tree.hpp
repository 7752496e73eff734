#pragma once
/// \file
/// \brief Contact search by a nanoflann kd-tree (Blanco and Rai 2014), radius queries per particle.
#include <algorithm>
#include <memory>
#include <utility>
#include <vector>

#include <nanoflann.hpp>

#include "pipedem/search/concepts.hpp"

namespace pipedem::search {

/// \brief Builds a kd-tree over the centres (and, on a periodic axis, ghost images of the particles
/// within one cutoff of either end) and asks each particle for the centres within r_i + r_max + margin.
class KdTree {
 public:
  double skin = 0.0;  ///< [m]
  std::size_t leaf_size = 16;
  double skin_m() const { return skin; }

  void find_pairs(const dem::ParticleSet& p, const SearchDomain& d, double margin_m, std::vector<CandidatePair>& out) {
    out.clear();
    const auto n = static_cast<index_t>(p.size());
    if (n < 2) return;
    const double r_max = p.max_radius();
    const double reach = 2.0 * r_max + margin_m;
    build_points(p, d, reach);
    Cloud cloud{&points_};
    Tree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(leaf_size));
    std::vector<std::pair<index_t, double>> found;
    nanoflann::SearchParams params(32, 0.0f, false);
    for (index_t i = 0; i < n; ++i) {
      const Vec3 xi = points_.col(i);
      const double q = p.radius_m[i] + r_max + margin_m;
      found.clear();
      tree.radiusSearch(xi.data(), q * q, found, params);  // the L2 adaptor takes the radius squared
      for (const auto& [k, dist_sq] : found) {
        const index_t j = origin_[k];
        if (j <= i) continue;
        const double cut = p.radius_m[i] + p.radius_m[j] + margin_m;
        if (d.separation(xi, p.position_m.col(j)).squaredNorm() < cut * cut) out.push_back({i, j});
      }
    }
    sort_pairs(out);
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

 private:
  struct Cloud {
    const Mat3X* pts;
    std::size_t kdtree_get_point_count() const { return static_cast<std::size_t>(pts->cols()); }
    double kdtree_get_pt(std::size_t k, std::size_t dim) const {
      return (*pts)(static_cast<Eigen::Index>(dim), static_cast<Eigen::Index>(k));
    }
    template <class Box>
    bool kdtree_get_bbox(Box&) const { return false; }
  };
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 3, index_t>;

  void build_points(const dem::ParticleSet& p, const SearchDomain& d, double reach) {
    const auto n = static_cast<Eigen::Index>(p.size());
    origin_.resize(static_cast<std::size_t>(n));
    for (Eigen::Index i = 0; i < n; ++i) origin_[static_cast<std::size_t>(i)] = static_cast<index_t>(i);
    points_ = p.position_m;
    if (d.periodic_axis < 0) return;
    const int a = d.periodic_axis;
    const double l = d.hi_m - d.lo_m;
    for (Eigen::Index i = 0; i < n; ++i) {  // wrap, then add the images near either end
      double& x = points_(a, i);
      x = d.lo_m + std::fmod(std::fmod(x - d.lo_m, l) + l, l);
    }
    std::vector<Eigen::Index> ghost_of;
    std::vector<double> shift;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double x = points_(a, i);
      if (x - d.lo_m < reach) { ghost_of.push_back(i); shift.push_back(+l); }
      if (d.hi_m - x < reach) { ghost_of.push_back(i); shift.push_back(-l); }
    }
    points_.conservativeResize(3, n + static_cast<Eigen::Index>(ghost_of.size()));
    for (std::size_t g = 0; g < ghost_of.size(); ++g) {
      points_.col(n + static_cast<Eigen::Index>(g)) = points_.col(ghost_of[g]);
      points_(a, n + static_cast<Eigen::Index>(g)) += shift[g];
      origin_.push_back(static_cast<index_t>(ghost_of[g]));
    }
  }

  Mat3X points_;
  std::vector<index_t> origin_;
};

}  // namespace pipedem::search
