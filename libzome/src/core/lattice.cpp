#include "zome/lattice.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace zome {

const char* colorName(Color c) {
  switch (c) {
    case Color::Blue: return "blue";
    case Color::Yellow: return "yellow";
    case Color::Red: return "red";
  }
  return "?";
}

char colorLetter(Color c) {
  switch (c) {
    case Color::Blue: return 'B';
    case Color::Yellow: return 'Y';
    case Color::Red: return 'R';
  }
  return '?';
}

std::string StrutKind::name() const { return std::string(1, colorLetter(color)) + std::to_string(length); }

namespace {

// All vectors obtained from a prototype by cyclic permutations of the coordinates and every sign
// choice (zero coordinates keep one sign), deduplicated.
std::vector<GVec3> expand(const GVec3& proto) {
  std::set<GVec3> out;
  for (int shift = 0; shift < 3; ++shift) {
    GVec3 p{proto[(0 + shift) % 3], proto[(1 + shift) % 3], proto[(2 + shift) % 3]};
    for (int signs = 0; signs < 8; ++signs) {
      GVec3 q = p;
      for (int i = 0; i < 3; ++i)
        if (signs & (1 << i)) q[i] = -q[i];
      out.insert(q);
    }
  }
  return {out.begin(), out.end()};
}

// Canonical axis key: the vector or its negation, whichever is lexicographically larger.
GVec3 axisKey(const GVec3& v) { return std::max(v, -v); }

}  // namespace

Lattice::Lattice() {
  const Golden one{1, 0}, zero{0, 0}, phi{0, 1}, invPhi{-1, 1}, phi2{1, 1};
  struct Family {
    Color color;
    std::vector<GVec3> protos;  // length-0 strut vectors
  };
  // Length-0 struts (see header): b0 = 2φ²·unit, y0 = φ²(1,1,1)-type, r0 = φ²(0,φ,1)-type.
  const std::vector<Family> families = {
      {Color::Blue, {GVec3{2 * phi2, zero, zero}, phi2 * GVec3{one, phi, invPhi}}},
      {Color::Yellow, {phi2 * GVec3{one, one, one}, phi2 * GVec3{phi, zero, invPhi}}},
      {Color::Red, {phi2 * GVec3{zero, phi, one}}},
  };
  int next = 0;
  for (const Family& fam : families) {
    std::vector<GVec3> vecs;
    for (const GVec3& p : fam.protos) {
      auto e = expand(p);
      vecs.insert(vecs.end(), e.begin(), e.end());
    }
    // Order: by axis key, then the key's own direction first, its opposite second.
    std::sort(vecs.begin(), vecs.end(), [](const GVec3& u, const GVec3& v) {
      GVec3 ku = axisKey(u), kv = axisKey(v);
      if (ku != kv) return kv < ku;
      return (u == ku) && !(v == kv);
    });
    vecs.erase(std::unique(vecs.begin(), vecs.end()), vecs.end());
    const int first = next;
    for (size_t i = 0; i < vecs.size(); ++i) {
      Direction& d = directions_[next];
      d.index = next;
      d.color = fam.color;
      d.axis = (int)i / 2;
      d.opposite = first + (int)(i ^ 1);
      d.vector0 = vecs[i];
      d.unit = vecs[i].toDouble().normalized();
      ++next;
    }
  }
  ZOME_ASSERT(next == kNumDirections, "the Zome system must have 62 directions");
  for (const Direction& d : directions_) {
    ZOME_ASSERT(directions_[d.opposite].vector0 == -d.vector0, "opposite slots must be antiparallel");
    GVec3 v = d.vector0;
    for (int l = 0; l < kNumLengths; ++l) {
      const int id = d.index * kNumLengths + l;
      strutVectors_[id] = v;
      lengths_[id] = v.toDouble().norm();
      longest_ = std::max(longest_, lengths_[id]);
      strutIndex_.emplace(v, id);
      v = phi * v;
    }
  }
}

const Lattice& Lattice::instance() {
  static const Lattice lattice;
  return lattice;
}

std::optional<Strut> Lattice::strutFor(const GVec3& v) const {
  const int* id = strutIndex_.find(v);
  if (!id) return std::nullopt;
  return Strut::fromId(*id);
}

std::optional<int> Lattice::directionOf(const GVec3& v) const {
  if (v.isZero()) return std::nullopt;
  for (const Direction& d : directions_)
    if (parallel(d.vector0, v) && dot(d.vector0, v).sign() > 0) return d.index;
  return std::nullopt;
}

double Lattice::b0Length() { return 2.0 * (1.0 + 1.6180339887498948482); }

int Lattice::count(Color c) const {
  return (int)std::count_if(directions_.begin(), directions_.end(), [c](const Direction& d) { return d.color == c; });
}

}  // namespace zome
