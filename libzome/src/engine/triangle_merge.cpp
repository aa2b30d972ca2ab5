#include "triangle_merge.hpp"

#include <algorithm>
#include <optional>
#include <tuple>
#include <vector>

#include "zome/boundary_rule.hpp"
#include "zome/events.hpp"
#include "zome/panels.hpp"
#include "zome/surface_cache.hpp"
#include "zome/symmetry.hpp"

namespace zome {

namespace {

// What merging triangles t1 and t2 into `quad` saves (their costs minus the quad's), if the quad
// is a placement of the table (so a panel of P) and passes the rules of a placed panel: its cost samples and its 4-per-edge grid within the
// distance bounds (its tilt is theirs and its footprint their union, so those tests passed).
std::optional<double> mergeSaving(const std::vector<GVec3>& quad, const std::vector<GVec3>& t1,
                                  const std::vector<GVec3>& t2, SurfaceCache& cache, const GrowOptions& options) {
  PanelFit fq, f1, f2;
  PlacementRef at;
  if (!cache.fitOfPanel(quad, fq, &at) || !panelAdmissible(fq, options) ||
      !cache.gridAdmissible(quad[at.anchorCorner], at.strut, at.placement, options))
    return std::nullopt;
  if (!cache.fitOfPanel(t1, f1) || !cache.fitOfPanel(t2, f2)) return std::nullopt;
  return f1.cost + f2.cost - fq.cost;
}

struct Candidate {
  double saving;  // cost of the two triangles minus the quad's (0 on a plane: one part fewer is still better)
  int p, q, panelClass;
};

}  // namespace

int TriangleMerge::mergeAcrossPlane(Grower& g) {
  // Symmetry mode: a triangle (a, b, c) of the half with its edge a → b on the mirror plane, on
  // the front (the half ends there), and its image (c', b, a) are the quad (a, c', b, c). The
  // grower holds the half only, so the pair is recorded and mirrorHalfModel makes the quad.
  FrontMesh& Z = g.Z_;
  SurfaceCache& cache = *g.cache_;
  g.acrossPlane_.clear();
  for (int p = 0; p < Z.panelCount(); ++p) {
    const FrontPanel& f = Z.panel(p);
    if (!f.alive || f.n != 3) continue;
    for (int i = 0; i < 3; ++i) {
      const int a = f.v[i], b = f.v[(i + 1) % 3], c = f.v[(i + 2) % 3];
      const GVec3 &A = Z.position(a), &B = Z.position(b), &C = Z.position(c);
      if (!onMirror(A) || !onMirror(B) || onMirror(C) || Z.halfedgePanel(b, a) >= 0) continue;
      const std::vector<GVec3> quad{A, mirrored(C), B, C};
      const std::optional<double> saving = mergeSaving(quad, Z.corners(p), {mirrored(C), B, A}, cache, g.options_);
      if (saving && *saving >= 0) g.acrossPlane_.push_back(p);
    }
  }
  return (int)g.acrossPlane_.size();
}

int TriangleMerge::run(Grower& g) {
  FrontMesh& Z = g.Z_;
  SurfaceCache& cache = *g.cache_;
  const PanelTable& table = PanelTable::instance();
  std::vector<Candidate> candidates;
  for (int p = 0; p < Z.panelCount(); ++p) {
    const FrontPanel& f = Z.panel(p);
    if (!f.alive || f.n != 3) continue;
    for (int i = 0; i < 3; ++i) {
      const int q = Z.halfedgePanel(f.v[(i + 1) % 3], f.v[i]);
      if (q <= p || Z.panel(q).n != 3) continue;  // each pair once, from its smaller id
      const std::vector<GVec3> quad = Z.mergedQuad(p, q);
      const int panelClass = table.classify(quad);
      if (panelClass < 0) continue;  // not coplanar, not strictly convex, or adjacent edges parallel
      const std::optional<double> saving = mergeSaving(quad, Z.corners(p), Z.corners(q), cache, g.options_);
      if (saving && *saving >= 0) candidates.push_back({*saving, p, q, panelClass});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return std::tie(b.saving, a.p, a.q) < std::tie(a.saving, b.p, b.q);
  });
  std::vector<char> used(Z.panelCount(), 0);
  MergeEvent e;
  e.step = g.stats_.steps;
  for (const Candidate& c : candidates) {
    if (used[c.p] || used[c.q]) continue;
    used[c.p] = used[c.q] = 1;
    e.removedPanels.push_back({c.p, c.q});
    e.removedCorners.push_back(Z.corners(c.p));
    e.removedCorners.push_back(Z.corners(c.q));
    const int quad = Z.mergeTriangles(c.p, c.q, c.panelClass);
    e.panels.push_back(quad);
    e.corners.push_back(Z.corners(quad));
  }
  if (g.observer_ && !e.panels.empty()) g.observer_->trianglesMerged(e);
  if (g.options_.symmetric) g.stats_.trianglesMergedAcrossPlane = mergeAcrossPlane(g);
  return (int)e.panels.size();
}

}  // namespace zome
