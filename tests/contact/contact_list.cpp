// The persistent contact list against brute force: memory order, merged duplicates, histories carried
// by key, the gather table, and the largest index gap the threads' shared pairs are found by.
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include <pipedem/contact/contact_list.hpp>

namespace contact_list_test {
using namespace pipedem;

struct Tag {
  double value = 0.0;
};

TEST_CASE("contact list: order, merged duplicates, histories by key, gather table and largest gap against brute force") {
  std::mt19937 rng(7);
  const index_t n = 500;
  std::uniform_int_distribution<index_t> any(0, n - 42), near(0, 40);
  contact::ContactList<Tag> list;
  std::map<std::uint64_t, double> carried;  // what each surviving key's history must be
  for (int round = 0; round < 3; ++round) {
    std::vector<contact::IndexPair> fresh;
    std::vector<std::uint64_t> keys;
    for (int k = 0; k < 3000; ++k) {
      const index_t i = any(rng), j = i + 1 + near(rng);
      const bool swap = k % 3 == 0;  // either body may come first
      fresh.push_back(swap ? contact::IndexPair{j, i} : contact::IndexPair{i, j});
      keys.push_back(swap ? contact::pair_key(j, i) : contact::pair_key(i, j));  // ids = indices here
      if (k % 10 == 0) {  // given twice
        fresh.push_back(fresh.back());
        keys.push_back(keys.back());
      }
    }
    list.rebuild(fresh, keys, n, true);
    // brute force: unique keys, each history as carried, memory order by the smaller index
    std::set<std::uint64_t> unique(keys.begin(), keys.end());
    REQUIRE(list.size() == unique.size());
    index_t gap = 0;
    for (std::size_t q = 0; q < list.size(); ++q) {
      const auto [i, j] = list.pairs[q];
      gap = std::max(gap, std::max(i, j) - std::min(i, j));
      if (q > 0) CHECK(std::min(list.pairs[q - 1].i, list.pairs[q - 1].j) <= std::min(i, j));
      const auto it = carried.find(list.keys[q]);
      CHECK(list.history[q].value == (it == carried.end() ? 0.0 : it->second));
    }
    CHECK(list.largest_gap == gap);
    // every pair appears in the gather table once for each of its particles, in memory order
    std::size_t entries = 0;
    for (index_t p = 0; p < n; ++p)
      for (std::uint32_t e = list.gather_offsets[p]; e < list.gather_offsets[p + 1]; ++e, ++entries) {
        const auto& pair = list.pairs[list.gather_entries[e] >> 1];
        CHECK(((list.gather_entries[e] & 1u) ? pair.j : pair.i) == p);
        if (e > list.gather_offsets[p]) CHECK((list.gather_entries[e - 1] >> 1) < (list.gather_entries[e] >> 1));
      }
    CHECK(entries == 2 * list.size());
    // the next round carries these
    carried.clear();
    for (std::size_t q = 0; q < list.size(); ++q) {
      list.history[q].value = static_cast<double>(q) + 0.5 + round;
      carried[list.keys[q]] = list.history[q].value;
    }
  }
  // renumbered particles: the gap follows the new indices
  std::vector<index_t> reversed(n);
  for (index_t k = 0; k < n; ++k) reversed[k] = (k * 7) % n;  // 7 and 500 coprime: a permutation
  list.reindex(reversed, true);
  index_t gap = 0;
  for (const auto& p : list.pairs) gap = std::max(gap, std::max(p.i, p.j) - std::min(p.i, p.j));
  CHECK(list.largest_gap == gap);
  CHECK(gap > 40);  // the permutation spread the pairs
}

}  // namespace contact_list_test
