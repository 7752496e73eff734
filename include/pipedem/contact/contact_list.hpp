#pragma once
/// \file
/// \brief The persistent contact list: candidate pairs with their histories, carried across
/// rebuilds by permanent keys, and a gather table for a deterministic per-particle sum.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "pipedem/core/types.hpp"

namespace pipedem::contact {

/// A pair by current indices: body i (always a particle) and body j (a particle or a wall).
struct IndexPair {
  index_t i, j;
};

/// \brief Half list (each pair once) with one history per pair.
///
/// Keys are (permanent id of i) << 32 | (permanent id of j, or the wall index), so histories
/// survive reordering. Pairs are kept sorted by key, and a rebuild merges old and new by key.
/// The gather table lists, per particle, its pairs in a fixed order (entry = 2 pair + is_j), so a
/// per-particle sum gives the same bits for any thread count.
template <class History>
struct ContactList {
  std::vector<IndexPair> pairs;
  std::vector<std::uint64_t> keys;
  std::vector<History> history;
  std::vector<std::uint32_t> gather_offsets;  ///< size n_particles + 1
  std::vector<std::uint32_t> gather_entries;

  std::size_t size() const { return pairs.size(); }

  /// \brief Replace the pairs by `fresh` (keys given), keeping the history of every pair whose key
  /// survives; new pairs start from History{}. `fresh_keys` need not be sorted nor unique.
  void rebuild(std::vector<IndexPair>& fresh, std::vector<std::uint64_t>& fresh_keys, std::size_t n_particles,
               bool j_is_particle) {
    // Sort the fresh list by key through an index permutation.
    order_.resize(fresh.size());
    for (std::size_t k = 0; k < order_.size(); ++k) order_[k] = static_cast<std::uint32_t>(k);
    std::sort(order_.begin(), order_.end(),
              [&](std::uint32_t a, std::uint32_t b) { return fresh_keys[a] < fresh_keys[b]; });
    new_pairs_.clear();
    new_keys_.clear();
    new_history_.clear();
    std::size_t old = 0;
    for (std::size_t k = 0; k < order_.size(); ++k) {
      const std::uint64_t key = fresh_keys[order_[k]];
      if (!new_keys_.empty() && new_keys_.back() == key) continue;  // a pair given twice
      new_pairs_.push_back(fresh[order_[k]]);
      new_keys_.push_back(key);
      while (old < keys.size() && keys[old] < key) ++old;
      new_history_.push_back(old < keys.size() && keys[old] == key ? history[old] : History{});
    }
    pairs.swap(new_pairs_);
    keys.swap(new_keys_);
    history.swap(new_history_);
    build_gather(n_particles, j_is_particle);
  }

  /// Re-point pairs at new indices after the particles were permuted (new index of old index k is
  /// new_index[k]); keys and histories stay.
  void reindex(const std::vector<index_t>& new_index, bool j_is_particle) {
    for (auto& p : pairs) {
      p.i = new_index[p.i];
      if (j_is_particle) p.j = new_index[p.j];
    }
  }

 private:
  void build_gather(std::size_t n, bool j_is_particle) {
    gather_offsets.assign(n + 1, 0);
    for (const auto& p : pairs) {
      ++gather_offsets[p.i + 1];
      if (j_is_particle) ++gather_offsets[p.j + 1];
    }
    for (std::size_t k = 0; k < n; ++k) gather_offsets[k + 1] += gather_offsets[k];
    gather_entries.resize(gather_offsets[n]);
    fill_.assign(gather_offsets.begin(), gather_offsets.end() - 1);
    for (std::size_t q = 0; q < pairs.size(); ++q) {
      gather_entries[fill_[pairs[q].i]++] = static_cast<std::uint32_t>(2 * q);
      if (j_is_particle) gather_entries[fill_[pairs[q].j]++] = static_cast<std::uint32_t>(2 * q + 1);
    }
  }
  std::vector<std::uint32_t> order_, fill_;
  std::vector<IndexPair> new_pairs_;
  std::vector<std::uint64_t> new_keys_;
  std::vector<History> new_history_;
};

inline std::uint64_t pair_key(id_t a, id_t b) { return (static_cast<std::uint64_t>(a) << 32) | b; }

}  // namespace pipedem::contact
