#include "zome/panels.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>

#include "zome/planes.hpp"

namespace zome {

namespace {

// Strictly positive turn at a corner: (a × b) · n > 0.
bool leftTurn(const GVec3& a, const GVec3& b, const GVec3& n) { return dot(cross(a, b), n).sign() > 0; }

// Base-9 code of a canonical kind sequence (3 or 4 digits), used as a dense array index.
int kindCode(const std::vector<int>& seq) {
  int c = 0;
  for (int k : seq) c = c * kNumStrutKinds + k;
  return c;
}

constexpr int kTriCodes = kNumStrutKinds * kNumStrutKinds * kNumStrutKinds;
constexpr int kQuadCodes = kTriCodes * kNumStrutKinds;

StrutKind kindFromIndex(int i) { return {(Color)(i / kNumLengths), i % kNumLengths}; }

}  // namespace

std::vector<int> canonicalKindSequence(const std::vector<int>& kinds) {
  const size_t n = kinds.size();
  std::vector<int> best;
  for (int dir = 0; dir < 2; ++dir) {
    for (size_t r = 0; r < n; ++r) {
      std::vector<int> cand(n);
      for (size_t i = 0; i < n; ++i) cand[i] = dir == 0 ? kinds[(r + i) % n] : kinds[(r + n - i) % n];
      if (best.empty() || cand < best) best = std::move(cand);
    }
  }
  return best;
}

PanelTable::PanelTable() {
  const auto t0 = std::chrono::steady_clock::now();
  const Lattice& L = Lattice::instance();
  const PlaneSet& P = PlaneSet::instance();

  // Pass 1: enumerate every placement on every strut (class still unknown).
  std::array<std::vector<Placement>, kNumStruts> quads;
  for (int sid = 0; sid < kNumStruts; ++sid) {
    const Strut s = Strut::fromId(sid);
    const GVec3& v = L.strutVector(s);
    std::vector<Placement>& out = table_[sid];
    std::vector<Placement>& outQ = quads[sid];
    for (int tid = 0; tid < kNumStruts; ++tid) {
      const Strut t = Strut::fromId(tid);
      const int plane = P.planeOf(s.direction, t.direction);
      if (plane < 0) continue;  // adjacent edges must not be parallel
      const GVec3& vt = L.strutVector(t);
      const GVec3 c2 = v + vt;
      const GVec3 n = cross(v, vt);

      // Triangle: the closing edge from corner 2 back to the start. A non-degenerate triangle
      // turns the same way at all three corners, so it is strictly convex.
      if (auto c = L.strutFor(-c2)) {
        Placement p;
        p.corners = 3;
        p.offset = {GVec3{}, v, c2, GVec3{}};
        p.edges = {s, t, *c, Strut{}};
        p.plane = plane;
        p.normal = n;
        out.push_back(p);
      }

      // Quads: the third edge lies in the plane of s and t (planarity), turns left at corner 2.
      for (int du : P.plane(plane).directions) {
        for (int lu = 0; lu < kNumLengths; ++lu) {
          const Strut u{du, lu};
          const GVec3& vu = L.strutVector(u);
          if (!leftTurn(vt, vu, n)) continue;
          const GVec3 c3 = c2 + vu;
          auto c = L.strutFor(-c3);
          if (!c) continue;
          const GVec3& vc = L.strutVector(*c);
          if (!leftTurn(vu, vc, n) || !leftTurn(vc, v, n)) continue;
          Placement p;
          p.corners = 4;
          p.offset = {GVec3{}, v, c2, c3};
          p.edges = {s, t, u, *c};
          p.plane = plane;
          p.normal = n;
          outQ.push_back(p);
        }
      }
    }
  }

  // Pass 2: the classes are the distinct canonical kind sequences, sorted.
  auto keyOf = [&L](const Placement& p) {
    std::vector<int> k(p.corners);
    for (int i = 0; i < p.corners; ++i) k[i] = L.kind(p.edges[i]).index();
    return canonicalKindSequence(k);
  };
  std::set<std::vector<int>> triKeys, quadKeys;
  for (int sid = 0; sid < kNumStruts; ++sid) {
    for (const Placement& p : table_[sid]) triKeys.insert(keyOf(p));
    for (const Placement& p : quads[sid]) quadKeys.insert(keyOf(p));
  }
  std::vector<int> triClass(kTriCodes, -1), quadClass(kQuadCodes, -1);
  auto addClass = [this](const std::vector<int>& key) {
    PanelClass c;
    c.index = (int)classes_.size();
    c.corners = (int)key.size();
    for (int k : key) c.edgeKinds.push_back(kindFromIndex(k));
    c.parallelogram = key.size() == 4 && key[0] == key[2] && key[1] == key[3];
    char buf[16];
    if (c.corners == 3)
      std::snprintf(buf, sizeof buf, "T%02d", c.index + 1);
    else
      std::snprintf(buf, sizeof buf, "Q%03d", c.index - numTriangles_ + 1);
    c.name = buf;
    classes_.push_back(std::move(c));
  };
  for (const auto& key : triKeys) {
    triClass[kindCode(key)] = (int)classes_.size();
    addClass(key);
  }
  numTriangles_ = (int)classes_.size();
  for (const auto& key : quadKeys) {
    quadClass[kindCode(key)] = (int)classes_.size();
    addClass(key);
  }
  numQuads_ = (int)classes_.size() - numTriangles_;
  triClass_ = std::move(triClass);
  quadClass_ = std::move(quadClass);

  for (int sid = 0; sid < kNumStruts; ++sid) {
    std::vector<Placement>& out = table_[sid];
    triangleCount_[sid] = (int)out.size();
    totalTri_ += (long)out.size();
    totalQuad_ += (long)quads[sid].size();
    out.insert(out.end(), quads[sid].begin(), quads[sid].end());
    out.shrink_to_fit();
    for (Placement& p : out) {
      const auto key = keyOf(p);
      p.panelClass = (p.corners == 3 ? triClass_ : quadClass_)[kindCode(key)];
      ++classes_[p.panelClass].placements;
    }
  }
  buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

const PanelTable& PanelTable::instance() {
  static const PanelTable table;
  return table;
}

int PanelTable::parallelogramCount() const {
  return (int)std::count_if(classes_.begin(), classes_.end(), [](const PanelClass& c) { return c.parallelogram; });
}

int PanelTable::classOfKinds(const std::vector<StrutKind>& kinds) const {
  if (kinds.size() != 3 && kinds.size() != 4) return -1;
  std::vector<int> k;
  for (const StrutKind& s : kinds) {
    const int i = s.index();
    if (i < 0 || i >= kNumStrutKinds) return -1;
    k.push_back(i);
  }
  const int code = kindCode(canonicalKindSequence(k));
  return (kinds.size() == 3 ? triClass_ : quadClass_)[code];
}

int PanelTable::classify(const std::vector<GVec3>& corners) const {
  const Lattice& L = Lattice::instance();
  const int n = (int)corners.size();
  if (n != 3 && n != 4) return -1;
  std::vector<GVec3> e(n);
  std::vector<StrutKind> kinds;
  for (int i = 0; i < n; ++i) {
    e[i] = corners[(i + 1) % n] - corners[i];
    auto s = L.strutFor(e[i]);
    if (!s) return -1;
    kinds.push_back(L.kind(*s));
  }
  const GVec3 normal = cross(e[0], e[1]);
  if (normal.isZero()) return -1;
  if (n == 4 && !dot(normal, e[2]).isZero()) return -1;  // not planar
  for (int i = 0; i < n; ++i)
    if (!leftTurn(e[i], e[(i + 1) % n], normal)) return -1;  // reflex, straight or folded corner
  return classOfKinds(kinds);
}

double PanelTable::averageTriangles() const { return (double)totalTri_ / kNumStruts; }
double PanelTable::averageQuads() const { return (double)totalQuad_ / kNumStruts; }

}  // namespace zome
