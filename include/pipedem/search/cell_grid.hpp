#pragma once
/// \file
/// \brief Uniform cell grid (linked cells): particles binned into cubes at least one cutoff wide,
/// pairs tested only between neighbouring cells.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "pipedem/search/concepts.hpp"

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace pipedem::search {

/// \brief Cells of side >= 2 r_max + margin over the particles' bounding box (the period along a
/// periodic axis). The grid never holds more than a few cells per particle: a scattered cloud gets
/// larger cells. Rebuilt on every call; pair candidates are exact (see ContactSearch), in cell order.
class CellGrid {
 public:
  double skin = 0.0;  ///< [m]; 0: the soil calls the search every step
  double skin_m() const { return skin; }

  void find_pairs(const dem::ParticleSet& p, const SearchDomain& d, double margin_m, std::vector<CandidatePair>& out) {
    out.clear();
    const auto n = static_cast<index_t>(p.size());
    if (n < 2) return;
    bin(p, d, 2.0 * p.max_radius() + margin_m);
    int threads = 1;
#if defined(_OPENMP)
    threads = omp_get_max_threads();
#endif
    buffers_.resize(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads)
    {
      int t = 0;
#if defined(_OPENMP)
      t = omp_get_thread_num();
#endif
      auto& buf = buffers_[static_cast<std::size_t>(t)];
      buf.clear();
      std::array<std::uint32_t, 27> near{};
      const auto ncell = static_cast<std::int64_t>(cell_count());
      // Cell by cell, each pair of cells once, and within a cell each pair once. With at least 3
      // cells along a periodic axis (or none periodic), the 13 forward offsets of a half stencil
      // name each neighbouring cell pair once; otherwise offsets can meet the same cell twice, and
      // the distinct neighbours are collected instead.
      const bool half_stencil = periodic_axis_ < 0 || dims_[periodic_axis_] >= 3;
#pragma omp for schedule(static)
      for (std::int64_t cc = 0; cc < ncell; ++cc) {
        const auto c = static_cast<std::uint32_t>(cc);
        if (start_[c] == start_[c + 1]) continue;
        const int count = half_stencil ? forward_cells(c, near) : neighbour_cells(c, near);
        for (std::uint32_t a = start_[c]; a < start_[c + 1]; ++a) {
          const index_t i = members_[a];
          const Vec3 xi = p.position_m.col(i);
          const double ri = p.radius_m[i];
          for (int nb = 0; nb < count; ++nb) {
            const std::uint32_t other = near[nb];
            if (!half_stencil && other < c) continue;
            for (std::uint32_t b = other == c ? a + 1 : start_[other]; b < start_[other + 1]; ++b) {
              const index_t j = members_[b];
              const double cut = ri + p.radius_m[j] + margin_m;  // the same expression as BruteForce
              if (d.separation(xi, p.position_m.col(j)).squaredNorm() < cut * cut)
                buf.push_back(i < j ? CandidatePair{i, j} : CandidatePair{j, i});
            }
          }
        }
      }
    }
    std::size_t total = 0;
    for (const auto& b : buffers_) total += b.size();
    out.reserve(total);
    for (const auto& b : buffers_) out.insert(out.end(), b.begin(), b.end());
  }

  /// Cell index of each particle, from the last call (the soil uses it to reorder by cell).
  const std::vector<std::uint32_t>& cell_of() const { return cell_of_; }
  std::size_t cell_count() const { return static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2]; }

 private:
  void bin(const dem::ParticleSet& p, const SearchDomain& d, double min_side) {
    const auto n = p.size();
    Vec3 lo = p.position_m.rowwise().minCoeff(), hi = p.position_m.rowwise().maxCoeff();
    if (d.periodic_axis >= 0) {
      lo[d.periodic_axis] = d.lo_m;
      hi[d.periodic_axis] = d.hi_m;
    }
    double side = min_side;
    for (;;) {  // enlarge the cells until there are at most about 2 per particle
      double cells = 1.0;
      for (int k = 0; k < 3; ++k) cells *= cells_along(k, lo, hi, side, d);
      if (cells <= 2.0 * static_cast<double>(n) + 27.0) break;
      side *= 1.26;
    }
    for (int k = 0; k < 3; ++k) {
      dims_[k] = static_cast<int>(cells_along(k, lo, hi, side, d));
      lo_[k] = lo[k];
      // the period is divided exactly, so that cells tile it
      inv_side_[k] = (k == d.periodic_axis) ? dims_[k] / (d.hi_m - d.lo_m) : 1.0 / side;
    }
    periodic_axis_ = d.periodic_axis;
    cell_of_.resize(n);
    const std::size_t ncell = cell_count();
    start_.assign(ncell + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      std::array<int, 3> c{};
      for (int k = 0; k < 3; ++k) {
        double x = p.position_m(k, static_cast<Eigen::Index>(i));
        if (k == d.periodic_axis) x = d.lo_m + std::fmod(std::fmod(x - d.lo_m, d.hi_m - d.lo_m) + (d.hi_m - d.lo_m), d.hi_m - d.lo_m);
        c[k] = std::clamp(static_cast<int>((x - lo_[k]) * inv_side_[k]), 0, dims_[k] - 1);
      }
      cell_of_[i] = static_cast<std::uint32_t>((c[2] * dims_[1] + c[1]) * dims_[0] + c[0]);
      ++start_[cell_of_[i] + 1];
    }
    for (std::size_t c = 0; c < ncell; ++c) start_[c + 1] += start_[c];
    members_.resize(n);
    fill_.assign(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) members_[fill_[cell_of_[i]]++] = static_cast<index_t>(i);
  }

  static double cells_along(int k, const Vec3& lo, const Vec3& hi, double side, const SearchDomain& d) {
    if (k == d.periodic_axis) return std::max(1.0, std::floor((d.hi_m - d.lo_m) / side));
    return std::floor((hi[k] - lo[k]) / side) + 1.0;
  }

  /// `cell` itself, then its forward neighbours (half of the 26, by offset); wraps along the
  /// periodic axis.
  int forward_cells(std::uint32_t cell, std::array<std::uint32_t, 27>& out) const {
    static constexpr int offsets[13][3] = {{1, 0, 0},  {-1, 1, 0}, {0, 1, 0},  {1, 1, 0},   {-1, -1, 1},
                                           {0, -1, 1}, {1, -1, 1}, {-1, 0, 1}, {0, 0, 1},   {1, 0, 1},
                                           {-1, 1, 1}, {0, 1, 1},  {1, 1, 1}};
    const int cx = static_cast<int>(cell % dims_[0]);
    const int cy = static_cast<int>((cell / dims_[0]) % dims_[1]);
    const int cz = static_cast<int>(cell / (static_cast<std::uint32_t>(dims_[0]) * dims_[1]));
    int count = 0;
    out[count++] = cell;
    for (const auto& o : offsets) {
      std::array<int, 3> q{cx + o[0], cy + o[1], cz + o[2]};
      bool inside = true;
      for (int k = 0; k < 3; ++k) {
        if (k == periodic_axis_) q[k] = (q[k] + dims_[k]) % dims_[k];
        else if (q[k] < 0 || q[k] >= dims_[k]) inside = false;
      }
      if (inside) out[count++] = static_cast<std::uint32_t>((q[2] * dims_[1] + q[1]) * dims_[0] + q[0]);
    }
    return count;
  }

  /// The distinct cells around `cell` (itself included); wraps along the periodic axis.
  int neighbour_cells(std::uint32_t cell, std::array<std::uint32_t, 27>& out) const {
    const int cx = static_cast<int>(cell % dims_[0]);
    const int cy = static_cast<int>((cell / dims_[0]) % dims_[1]);
    const int cz = static_cast<int>(cell / (static_cast<std::uint32_t>(dims_[0]) * dims_[1]));
    const std::array<int, 3> c{cx, cy, cz};
    int count = 0;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          std::array<int, 3> q{c[0] + dx, c[1] + dy, c[2] + dz};
          bool inside = true;
          for (int k = 0; k < 3; ++k) {
            if (k == periodic_axis_) q[k] = (q[k] + dims_[k]) % dims_[k];
            else if (q[k] < 0 || q[k] >= dims_[k]) inside = false;
          }
          if (!inside) continue;
          const auto id = static_cast<std::uint32_t>((q[2] * dims_[1] + q[1]) * dims_[0] + q[0]);
          if (std::find(out.begin(), out.begin() + count, id) == out.begin() + count) out[count++] = id;
        }
    return count;
  }

  std::array<int, 3> dims_{1, 1, 1};
  std::array<double, 3> lo_{}, inv_side_{};
  int periodic_axis_ = -1;
  std::vector<std::uint32_t> cell_of_, start_, fill_;
  std::vector<index_t> members_;
  std::vector<std::vector<CandidatePair>> buffers_;
};

}  // namespace pipedem::search
