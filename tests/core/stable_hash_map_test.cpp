#include <gtest/gtest.h>

#include <random>
#include <unordered_map>

#include "zome/gvec.hpp"
#include "zome/stable_hash_map.hpp"

using namespace zome;

namespace {

// A hash with 8 values: long probe runs, wrap-around at the table's end and backward shifts
// across other keys' home slots all happen.
struct FewBuckets {
  size_t operator()(int k) const noexcept { return (size_t)((k % 8 + 8) % 8); }
};

}  // namespace

TEST(StableHashMap, AgreesWithUnorderedMapUnderInsertsAndErasesWithCollidingHashes) {
  StableHashMap<int, int, FewBuckets> map;
  std::unordered_map<int, int> ref;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> key(-300, 300), op(0, 9);
  for (int it = 0; it < 20000; ++it) {
    const int k = key(rng);
    if (op(rng) < 6) {
      const auto r = map.emplace(k, it);
      const bool inserted = ref.emplace(k, it).second;
      ASSERT_EQ(r.second, inserted);
      ASSERT_EQ(*r.first, ref.at(k));  // an existing key keeps its value
    } else {
      ASSERT_EQ(map.erase(k), ref.erase(k) == 1) << "erase " << k << " at " << it;
    }
    ASSERT_EQ(map.size(), ref.size());
    if (it % 97 == 0)  // every key present is found with its value, every other one is not
      for (int q = -300; q <= 300; ++q) {
        const int* v = map.find(q);
        const auto r = ref.find(q);
        ASSERT_EQ(v != nullptr, r != ref.end()) << q << " at " << it;
        if (v) {
          ASSERT_EQ(*v, r->second);
        }
      }
  }
}

TEST(StableHashMap, ReferencesStayValidWhileTheTableGrows) {
  StableHashMap<GVec3, double, std::hash<GVec3>> map;
  const GVec3 first{{1, 2}, {3, 4}, {5, 6}};
  const double* v = map.emplace(first, 0.5).first;
  for (int i = 0; i < 5000; ++i) map.emplace(GVec3{{i, 0}, {0, i}, {i, -i}}, (double)i);
  EXPECT_EQ(map.find(first), v);
  EXPECT_EQ(*v, 0.5);
  EXPECT_EQ(map.size(), 5001u);
  EXPECT_NE(map.find(GVec3{{4999, 0}, {0, 4999}, {4999, -4999}}), nullptr);
  EXPECT_EQ(map.find(GVec3{{5000, 0}, {0, 5000}, {5000, -5000}}), nullptr);
  map.clear();
  EXPECT_TRUE(map.empty());
  EXPECT_EQ(map.find(first), nullptr);
}
