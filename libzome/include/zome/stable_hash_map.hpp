#pragma once
/// @file stable_hash_map.hpp
/// StableHashMap: the exact-key hash map of the engine's hot lookups (projections of lattice
/// points, node ids by position). The search asks it tens of millions of times per model, mostly
/// for keys it does not hold; std::unordered_map's chained buckets (a prime modulo and a pointer
/// chase per probe) cost 10–15 % of a growth. Here a probe reads one open-addressing slot of
/// 8 bytes (a 32-bit tag of the hash and an entry index) and touches the entry only when the tag
/// matches. Entries live in a std::deque, so a reference to a value stays valid across inserts
/// (SurfaceCache hands them out after releasing its lock). Not thread-safe by itself.
#include <cstdint>
#include <deque>
#include <utility>
#include <vector>

namespace zome {

/// splitmix64's finaliser: spreads every bit of v over the result, so that the low bits of a
/// weak hash can pick a slot (StableHashMap, the mesh's projection cache).
inline uint64_t mixBits(uint64_t v) {
  v ^= v >> 30;
  v *= 0xbf58476d1ce4e5b9ULL;
  v ^= v >> 27;
  v *= 0x94d049bb133111ebULL;
  v ^= v >> 31;
  return v;
}

template <class Key, class Value, class Hash>
class StableHashMap {
public:
  using Entry = std::pair<Key, Value>;

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }

  /// The value at `key`, or nullptr.
  const Value* find(const Key& key) const {
    if (slots_.empty()) return nullptr;
    const uint64_t h = mixBits(hash_(key));
    const uint32_t tag = tagOf(h);
    for (size_t i = h & mask_;; i = (i + 1) & mask_) {
      const Slot s = slots_[i];
      if (s.index == kEmpty) return nullptr;
      if (s.tag == tag && entries_[s.index].first == key) return &entries_[s.index].second;
    }
  }
  Value* find(const Key& key) { return const_cast<Value*>(static_cast<const StableHashMap*>(this)->find(key)); }
  bool contains(const Key& key) const { return find(key) != nullptr; }

  /// Inserts (key, value) unless `key` is present; returns the stored value and whether it was inserted.
  template <class V>
  std::pair<Value*, bool> emplace(const Key& key, V&& value) {
    if (Value* v = find(key)) return {v, false};
    if ((size_ + 1) * 2 > slots_.size()) grow();
    const uint64_t h = mixBits(hash_(key));
    size_t i = h & mask_;
    while (slots_[i].index != kEmpty) i = (i + 1) & mask_;
    entries_.emplace_back(key, std::forward<V>(value));
    slots_[i] = {tagOf(h), (uint32_t)(entries_.size() - 1)};
    ++size_;
    return {&entries_.back().second, true};
  }

  /// Removes `key` (backward-shift deletion keeps every probe chain unbroken). The entry's
  /// storage is not reused: erasing is rare (repairs), so the deque only grows.
  bool erase(const Key& key) {
    if (slots_.empty()) return false;
    const uint64_t h = mixBits(hash_(key));
    const uint32_t tag = tagOf(h);
    size_t i = h & mask_;
    for (;; i = (i + 1) & mask_) {
      const Slot s = slots_[i];
      if (s.index == kEmpty) return false;
      if (s.tag == tag && entries_[s.index].first == key) break;
    }
    for (size_t j = (i + 1) & mask_;; j = (j + 1) & mask_) {
      const Slot s = slots_[j];
      if (s.index == kEmpty) break;
      const size_t home = mixBits(hash_(entries_[s.index].first)) & mask_;
      // s may move into the hole at i unless its home lies cyclically in (i, j].
      if (((j - home) & mask_) >= ((j - i) & mask_)) {
        slots_[i] = s;
        i = j;
      }
    }
    slots_[i] = {0, kEmpty};
    --size_;
    return true;
  }

  void clear() {
    slots_.clear();
    entries_.clear();
    size_ = 0;
    mask_ = 0;
  }

private:
  struct Slot {
    uint32_t tag = 0;
    uint32_t index = kEmpty;
  };
  static constexpr uint32_t kEmpty = 0xffffffffu;
  static uint32_t tagOf(uint64_t h) { return (uint32_t)(h >> 32); }
  void grow() {
    const size_t n = slots_.empty() ? 64 : slots_.size() * 2;
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.assign(n, Slot{});
    mask_ = n - 1;
    for (const Slot& s : old) {
      if (s.index == kEmpty) continue;
      size_t i = mixBits(hash_(entries_[s.index].first)) & mask_;
      while (slots_[i].index != kEmpty) i = (i + 1) & mask_;
      slots_[i] = s;
    }
  }

  std::vector<Slot> slots_;
  std::deque<Entry> entries_;
  size_t size_ = 0;
  size_t mask_ = 0;
  Hash hash_;
};

}  // namespace zome
