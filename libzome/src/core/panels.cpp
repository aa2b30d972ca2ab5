#include "zome/panels.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <cstdio>
#include <set>

#include "zome/planes.hpp"

namespace zome {

namespace {

// Strictly positive turn at a corner: (a × b) · n > 0.
bool leftTurn(const GVec3& a, const GVec3& b, const GVec3& n) { return dot(cross(a, b), n).sign() > 0; }

// Base-9 code of the canonical form of a cyclic kind sequence k[0..n): the smallest code over
// all rotations and reversals (a dense array index; same order as the sequences).
int canonicalKindCode(const int* k, int n) {
  int best = -1;
  for (int dir = 0; dir < 2; ++dir)
    for (int r = 0; r < n; ++r) {
      int c = 0;
      for (int i = 0; i < n; ++i) c = c * kNumStrutKinds + (dir == 0 ? k[(r + i) % n] : k[(r + n - i) % n]);
      if (best < 0 || c < best) best = c;
    }
  return best;
}

constexpr int kTriCodes = kNumStrutKinds * kNumStrutKinds * kNumStrutKinds;
constexpr int kQuadCodes = kTriCodes * kNumStrutKinds;

// Congruence key of a convex quad: (kinds, |d02|², |d13|²) minimised over rotations/reversals.
std::array<int64_t, 8> quadShapeKey(const std::array<int, 4>& k, const GVec3* c) {
  const Golden d[2] = {norm2(c[2] - c[0]), norm2(c[3] - c[1])};
  std::array<int64_t, 8> best{};
  bool first = true;
  for (int dir = 0; dir < 2; ++dir)
    for (int r = 0; r < 4; ++r) {
      std::array<int64_t, 8> cand;
      // New corner j is old corner r+j (or r-j when reversed): new edge i is old edge r+i (or
      // r-i-1); in both cases the new diagonal 0-2 is old diagonal r%2, and 1-3 is (r+1)%2.
      for (int i = 0; i < 4; ++i) cand[i] = dir == 0 ? k[(r + i) % 4] : k[(r + 7 - i) % 4];
      const Golden& a = d[r % 2];
      const Golden& b = d[(r + 1) % 2];
      cand[4] = a.a;
      cand[5] = a.b;
      cand[6] = b.a;
      cand[7] = b.b;
      if (first || cand < best) best = cand;
      first = false;
    }
  return best;
}

std::array<int, 4> kindsOf(const Placement& p, const Lattice& L) {
  std::array<int, 4> k{};
  for (int i = 0; i < p.corners; ++i) k[i] = L.kind(p.edges[i]).index();
  return k;
}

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

  // Pass 1: enumerate every placement on every strut (class still unknown): triangles first,
  // then quads, each in (edge 1, edge 2) order. A scratch buffer keeps one exact-size allocation
  // per strut.
  std::vector<Placement> scratch;
  scratch.reserve(1024);
  for (int sid = 0; sid < kNumStruts; ++sid) {
    const Strut s = Strut::fromId(sid);
    const GVec3& v = L.strutVector(s);
    scratch.clear();
    // Triangles: the closing edge from corner 2 back to the start. A non-degenerate triangle
    // turns the same way at all three corners, so it is strictly convex.
    for (int tid = 0; tid < kNumStruts; ++tid) {
      const Strut t = Strut::fromId(tid);
      const int plane = P.planeOf(s.direction, t.direction);
      if (plane < 0) continue;  // adjacent edges must not be parallel
      const GVec3& vt = L.strutVector(t);
      const GVec3 c2 = v + vt;
      if (auto c = L.strutFor(-c2)) {
        Placement& p = scratch.emplace_back();
        p.corners = 3;
        p.offset = {GVec3{}, v, c2, GVec3{}};
        p.edges = {s, t, *c, Strut{}};
        p.plane = plane;
        p.normal = cross(v, vt);
      }
    }
    triangleCount_[sid] = (int)scratch.size();
    // Quads: the third edge lies in the plane of s and t (planarity). Strict convexity: every
    // corner turns the same way as corner 1 about the plane normal (parallel edges turn 0).
    for (int tid = 0; tid < kNumStruts; ++tid) {
      const Strut t = Strut::fromId(tid);
      const int plane = P.planeOf(s.direction, t.direction);
      if (plane < 0) continue;
      const int sigma = P.turn(s.direction, t.direction);
      const GVec3 c2 = v + L.strutVector(t);
      const GVec3 n = cross(v, L.strutVector(t));
      for (int du : P.plane(plane).directions) {
        if (P.turn(t.direction, du) != sigma) continue;
        for (int lu = 0; lu < kNumLengths; ++lu) {
          const Strut u{du, lu};
          const GVec3 c3 = c2 + L.strutVector(u);
          auto c = L.strutFor(-c3);
          if (!c || P.turn(du, c->direction) != sigma || P.turn(c->direction, s.direction) != sigma) continue;
          Placement& p = scratch.emplace_back();
          p.corners = 4;
          p.offset = {GVec3{}, v, c2, c3};
          p.edges = {s, t, u, *c};
          p.plane = plane;
          p.normal = n;
        }
      }
    }
    table_[sid].assign(scratch.begin(), scratch.end());
  }

  // Pass 2: the classes are the distinct canonical kind sequences, in ascending order (for
  // sequences of one length, the base-9 code orders like the sequence).
  auto codeOf = [&L](const Placement& p) {
    std::array<int, 4> k{};
    for (int i = 0; i < p.corners; ++i) k[i] = L.kind(p.edges[i]).index();
    return canonicalKindCode(k.data(), p.corners);
  };
  std::vector<char> usedTri(kTriCodes, 0), usedQuad(kQuadCodes, 0);
  for (auto& list : table_)
    for (Placement& p : list) {
      p.panelClass = codeOf(p);  // the code for now; replaced by the class index below
      (p.corners == 3 ? usedTri : usedQuad)[p.panelClass] = 1;
    }
  triClass_.assign(kTriCodes, -1);
  quadClass_.assign(kQuadCodes, -1);
  auto addClass = [this](int code, int corners) {
    PanelClass c;
    c.index = (int)classes_.size();
    c.corners = corners;
    std::vector<int> key(corners);
    for (int i = corners - 1; i >= 0; --i, code /= kNumStrutKinds) key[i] = code % kNumStrutKinds;
    for (int k : key) c.edgeKinds.push_back(kindFromIndex(k));
    c.parallelogram = corners == 4 && key[0] == key[2] && key[1] == key[3];
    char buf[16];
    if (corners == 3)
      std::snprintf(buf, sizeof buf, "T%02d", c.index + 1);
    else
      std::snprintf(buf, sizeof buf, "Q%03d", c.index - numTriangles_ + 1);
    c.name = buf;
    classes_.push_back(std::move(c));
  };
  for (int code = 0; code < kTriCodes; ++code)
    if (usedTri[code]) {
      triClass_[code] = (int)classes_.size();
      addClass(code, 3);
    }
  numTriangles_ = (int)classes_.size();
  for (int code = 0; code < kQuadCodes; ++code)
    if (usedQuad[code]) {
      quadClass_[code] = (int)classes_.size();
      addClass(code, 4);
    }
  numQuads_ = (int)classes_.size() - numTriangles_;

  // Shapes: a triangle is fixed by its edge lengths; a convex quad by its edge lengths and its two
  // squared diagonals (exact), canonical over the 8 relabelings of the loop.
  std::vector<std::set<std::array<int64_t, 8>>> shapes(classes_.size());
  for (int sid = 0; sid < kNumStruts; ++sid) {
    totalTri_ += triangleCount_[sid];
    totalQuad_ += (long)table_[sid].size() - triangleCount_[sid];
    for (Placement& p : table_[sid]) {
      p.panelClass = (p.corners == 3 ? triClass_ : quadClass_)[p.panelClass];
      ++classes_[p.panelClass].placements;
      if (p.corners == 4) shapes[p.panelClass].insert(quadShapeKey(kindsOf(p, L), p.offset.data()));
    }
  }
  // Shapes are numbered consecutively per class, in class order, then by key.
  shapeIndex_.resize(classes_.size());
  for (PanelClass& c : classes_) {
    c.firstShape = numShapes_;
    if (c.corners == 3) {
      c.shapes = 1;
    } else {
      for (const auto& key : shapes[c.index]) shapeIndex_[c.index].emplace(key, numShapes_ + (int)shapeIndex_[c.index].size());
      c.shapes = (int)shapes[c.index].size();
    }
    numShapes_ += c.shapes;
  }
  for (auto& list : table_)
    for (Placement& p : list)
      p.shape = p.corners == 3 ? classes_[p.panelClass].firstShape
                               : shapeIndex_[p.panelClass].at(quadShapeKey(kindsOf(p, L), p.offset.data()));
  for (int sid = 0; sid < kNumStruts; ++sid) {
    std::vector<std::pair<GVec3, int>> byLast;
    for (int i = 0; i < (int)table_[sid].size(); ++i)
      byLast.emplace_back(table_[sid][i].offset[table_[sid][i].corners - 1], i);
    std::sort(byLast.begin(), byLast.end());
    for (const auto& e : byLast) {
      lastCorner_[sid].push_back(e.first);
      byLastCorner_[sid].push_back(e.second);
    }
  }
  buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

PlacementRun PanelTable::placementsEndingAt(Strut s, const GVec3& lastOffset) const {
  const std::vector<GVec3>& keys = lastCorner_[s.id()];
  const auto range = std::equal_range(keys.begin(), keys.end(), lastOffset);
  const int* base = byLastCorner_[s.id()].data();
  return {base + (range.first - keys.begin()), base + (range.second - keys.begin())};
}

const PanelTable& PanelTable::instance() {
  static const PanelTable table;
  return table;
}

int PanelTable::parallelogramCount() const {
  return (int)std::count_if(classes_.begin(), classes_.end(), [](const PanelClass& c) { return c.parallelogram; });
}

int PanelTable::shapeOf(const std::vector<GVec3>& corners) const {
  const int cls = classify(corners);
  if (cls < 0) return -1;
  if (corners.size() == 3) return classes_[cls].firstShape;
  const Lattice& L = Lattice::instance();
  std::array<int, 4> k{};
  for (int i = 0; i < 4; ++i) k[i] = L.kind(*L.strutFor(corners[(i + 1) % 4] - corners[i])).index();
  const auto& index = shapeIndex_[cls];
  auto it = index.find(quadShapeKey(k, corners.data()));
  return it == index.end() ? -1 : it->second;
}

int PanelTable::classOfKinds(const std::vector<StrutKind>& kinds) const {
  if (kinds.size() != 3 && kinds.size() != 4) return -1;
  std::vector<int> k;
  for (const StrutKind& s : kinds) {
    const int i = s.index();
    if (i < 0 || i >= kNumStrutKinds) return -1;
    k.push_back(i);
  }
  const int code = canonicalKindCode(k.data(), (int)k.size());
  return (kinds.size() == 3 ? triClass_ : quadClass_)[code];
}

PlacementRef PanelTable::findPlacement(const std::vector<GVec3>& corners) const {
  const int n = (int)corners.size();
  if (n != 3 && n != 4) return {};
  for (int a = 0; a < n; ++a) {
    const GVec3& anchor = corners[a];
    const std::optional<Strut> s = Lattice::instance().strutFor(corners[(a + 1) % n] - anchor);
    if (!s) continue;
    const std::vector<Placement>& places = placements(*s);
    for (int k = 0; k < (int)places.size(); ++k) {
      const Placement& pl = places[k];
      if (pl.corners != n) continue;
      bool same = true;
      for (int i = 2; i < n && same; ++i) same = pl.offset[i] == corners[(a + i) % n] - anchor;
      if (same) return {a, s->id(), k};
    }
  }
  return {};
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
