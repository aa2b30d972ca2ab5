#pragma once
/// @file refused_struts.hpp
/// Struts a refill must not build again: the front edges of the segments whose fills deadlocked
/// and were repaired (docs/engine.md, "Deadlocks and repair"). The growth is deterministic, so a gap
/// peeled around a dead segment is otherwise refilled into the very same segment, and every
/// level of the repair ladder fails the same way. A fill's candidate whose new strut is one of
/// these is pruned (PruneReason::Repeat).
#include <cstddef>
#include <functional>
#include <utility>

#include "zome/gvec.hpp"
#include "zome/stable_hash_map.hpp"

namespace zome {

class RefusedStruts {
public:
  /// Refuses the strut between lattice points a and b (either way round).
  void add(const GVec3& a, const GVec3& b) { set_.emplace(key(a, b), '\1'); }
  bool contains(const GVec3& a, const GVec3& b) const { return !set_.empty() && set_.contains(key(a, b)); }
  bool empty() const { return set_.empty(); }
  size_t size() const { return set_.size(); }
  void clear() { set_.clear(); }

private:
  using Key = std::pair<GVec3, GVec3>;
  struct Hash {
    size_t operator()(const Key& k) const {
      const size_t a = std::hash<GVec3>()(k.first), b = std::hash<GVec3>()(k.second);
      return a ^ (b + 0x9e3779b97f4a7c15ull + (a << 6) + (a >> 2));
    }
  };
  static Key key(const GVec3& a, const GVec3& b) { return b < a ? Key{b, a} : Key{a, b}; }
  // Asked for every new strut of every candidate once a repair happened: open addressing
  // (StableHashMap) instead of std::unordered_set's bucket chains, 2 % of a repairing growth.
  StableHashMap<Key, char, Hash> set_;
};

}  // namespace zome
