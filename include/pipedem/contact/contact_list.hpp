#pragma once
/// \file
/// \brief The persistent contact list: candidate pairs with their histories, carried across
/// rebuilds by permanent keys, and a gather table for a deterministic per-particle sum.
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <utility>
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
/// survive reordering. Pairs are stored in memory order (by the smaller current index) for the
/// force loop; a key-sorted view merges old and new histories at a rebuild. The gather table lists,
/// per particle, its pairs in memory order (entry = 2 pair + is_j), which is the order of the other
/// body's current index: a per-particle sum adds the same terms in the same order whatever the
/// thread count, and a one-thread loop that adds each pair to its particles at once (Soil) gets
/// the same bits.
template <class History>
struct ContactList {
  std::vector<IndexPair> pairs;
  std::vector<std::uint64_t> keys;
  std::vector<History> history;
  std::vector<std::uint32_t> gather_offsets;  ///< size n_particles + 1
  std::vector<std::uint32_t> gather_entries;
  /// The largest |i - j| of a pair (a particle list's; a wall list's means nothing): no pair whose
  /// smaller index lies further before some index than this reaches past it.
  index_t largest_gap = 0;

  std::size_t size() const { return pairs.size(); }

  /// \brief Replace the pairs by `fresh` (keys given), keeping the history of every pair whose key
  /// survives; new pairs start from History{}. `fresh` and `fresh_keys` need not be sorted nor unique.
  void rebuild(std::vector<IndexPair>& fresh, std::vector<std::uint64_t>& fresh_keys, std::size_t n_particles,
               bool j_is_particle) {
    // memory order: by the smaller index (a counting sort), then the larger index and the key
    const auto lo = [&](std::uint32_t q) { return j_is_particle ? std::min(fresh[q].i, fresh[q].j) : fresh[q].i; };
    const auto hi = [&](std::uint32_t q) { return j_is_particle ? std::max(fresh[q].i, fresh[q].j) : fresh[q].j; };
    bucket_sort(order_, fresh.size(), n_particles, lo, [&](std::uint32_t a, std::uint32_t b) {
      return hi(a) != hi(b) ? hi(a) < hi(b) : fresh_keys[a] < fresh_keys[b];
    });
    new_pairs_.clear();
    new_keys_.clear();
    for (std::size_t k = 0; k < order_.size(); ++k) {
      const std::uint64_t key = fresh_keys[order_[k]];
      if (!new_keys_.empty() && new_keys_.back() == key) continue;  // a pair given twice
      new_pairs_.push_back(fresh[order_[k]]);
      new_keys_.push_back(key);
    }
    // histories: merge the key-sorted views of the old and the new list (keys lead with an id)
    std::uint64_t max_id = 0;
    for (const auto key : new_keys_) max_id = std::max(max_id, key >> 32);
    const auto id_of = [&](std::uint32_t q) { return static_cast<std::size_t>(new_keys_[q] >> 32); };
    const auto by_key = [&](std::uint32_t a, std::uint32_t b) { return new_keys_[a] < new_keys_[b]; };
    if (max_id < 4 * n_particles + 64) {
      bucket_sort(new_by_key_, new_keys_.size(), static_cast<std::size_t>(max_id) + 1, id_of, by_key);
    } else {  // sparse ids: a comparison sort
      new_by_key_.resize(new_keys_.size());
      for (std::size_t k = 0; k < new_by_key_.size(); ++k) new_by_key_[k] = static_cast<std::uint32_t>(k);
      std::sort(new_by_key_.begin(), new_by_key_.end(), by_key);
    }
    new_history_.assign(new_keys_.size(), History{});
    std::size_t old = 0;
    for (const std::uint32_t q : new_by_key_) {
      while (old < by_key_.size() && keys[by_key_[old]] < new_keys_[q]) ++old;
      if (old < by_key_.size() && keys[by_key_[old]] == new_keys_[q]) new_history_[q] = history[by_key_[old]];
    }
    pairs.swap(new_pairs_);
    keys.swap(new_keys_);
    history.swap(new_history_);
    by_key_.swap(new_by_key_);
    build_gather(n_particles, j_is_particle);
  }

  /// \brief Start from `keys` and their histories (another soil's springs, say), for the next
  /// rebuild to keep where the pairs are candidates then. Until that rebuild the list holds no pairs.
  void adopt(std::vector<std::uint64_t> adopted_keys, std::vector<History> histories) {
    pairs.clear();
    keys = std::move(adopted_keys);
    history = std::move(histories);
    by_key_.resize(keys.size());
    std::iota(by_key_.begin(), by_key_.end(), 0u);
    std::stable_sort(by_key_.begin(), by_key_.end(), [&](std::uint32_t x, std::uint32_t y) { return keys[x] < keys[y]; });
    gather_offsets.clear();
    gather_entries.clear();
    largest_gap = 0;
  }

  /// Re-point pairs at new indices after the particles were permuted (new index of old index k is
  /// new_index[k]); keys and histories stay.
  void reindex(const std::vector<index_t>& new_index, bool j_is_particle) {
    for (auto& p : pairs) {
      p.i = new_index[p.i];
      if (j_is_particle) p.j = new_index[p.j];
    }
    measure_gap();
  }

  /// The state a checkpoint keeps: the pairs, their histories and the key order the next rebuild
  /// merges against (the rest is scratch).
  template <class Archive>
  void state(Archive& ar) {
    ar(pairs, keys, history, gather_offsets, gather_entries, by_key_);
    measure_gap();
  }

 private:
  /// out = 0..count-1 ordered by bucket(q) in [0, buckets) (counting sort), then by `less` within a
  /// bucket (insertion sort: buckets hold a few pairs).
  template <class Bucket, class Less>
  void bucket_sort(std::vector<std::uint32_t>& out, std::size_t count, std::size_t buckets, Bucket bucket, Less less) {
    start_.assign(buckets + 1, 0);
    for (std::uint32_t q = 0; q < count; ++q) ++start_[bucket(q) + 1];
    for (std::size_t b = 0; b < buckets; ++b) start_[b + 1] += start_[b];
    out.resize(count);
    fill_.assign(start_.begin(), start_.end() - 1);
    for (std::uint32_t q = 0; q < count; ++q) out[fill_[bucket(q)]++] = q;
    for (std::size_t b = 0; b < buckets; ++b)
      for (std::uint32_t k = start_[b] + 1; k < start_[b + 1]; ++k)
        for (std::uint32_t m = k; m > start_[b] && less(out[m], out[m - 1]); --m) std::swap(out[m], out[m - 1]);
  }

  void measure_gap() {
    largest_gap = 0;
    for (const auto& p : pairs) largest_gap = std::max(largest_gap, std::max(p.i, p.j) - std::min(p.i, p.j));
  }

  void build_gather(std::size_t n, bool j_is_particle) {
    measure_gap();
    gather_offsets.assign(n + 1, 0);
    for (const auto& p : pairs) {
      ++gather_offsets[p.i + 1];
      if (j_is_particle) ++gather_offsets[p.j + 1];
    }
    for (std::size_t k = 0; k < n; ++k) gather_offsets[k + 1] += gather_offsets[k];
    gather_entries.resize(gather_offsets[n]);
    fill_.assign(gather_offsets.begin(), gather_offsets.end() - 1);
    for (std::uint32_t q = 0; q < pairs.size(); ++q) {  // in memory order
      gather_entries[fill_[pairs[q].i]++] = 2 * q;
      if (j_is_particle) gather_entries[fill_[pairs[q].j]++] = 2 * q + 1;
    }
  }
  std::vector<std::uint32_t> order_, fill_, start_, by_key_, new_by_key_;
  std::vector<IndexPair> new_pairs_;
  std::vector<std::uint64_t> new_keys_;
  std::vector<History> new_history_;
};

inline std::uint64_t pair_key(id_t a, id_t b) { return (static_cast<std::uint64_t>(a) << 32) | b; }

}  // namespace pipedem::contact
