#include "triangle_merge.hpp"

#include <algorithm>
#include <tuple>
#include <vector>

#include "zome/boundary_rule.hpp"
#include "zome/events.hpp"
#include "zome/panels.hpp"
#include "zome/surface_cache.hpp"
#include "zome/symmetry.hpp"

namespace zome {

namespace {

// The cached fit of a panel given by its corners, or false if it is no placement of the table.
bool fitOfCorners(const std::vector<GVec3>& corners, SurfaceCache& cache, PanelFit& fit, PlacementRef& at) {
  at = PanelTable::instance().findPlacement(corners);
  if (at.anchorCorner < 0) return false;
  fit = cache.fit(corners[at.anchorCorner], at.strut, at.placement);
  return true;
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
  const PanelTable& table = PanelTable::instance();
  g.acrossPlane_.clear();
  for (int p = 0; p < Z.panelCount(); ++p) {
    const FrontPanel& f = Z.panel(p);
    if (!f.alive || f.n != 3) continue;
    for (int i = 0; i < 3; ++i) {
      const int a = f.v[i], b = f.v[(i + 1) % 3], c = f.v[(i + 2) % 3];
      const GVec3 &A = Z.position(a), &B = Z.position(b), &C = Z.position(c);
      if (!onMirror(A) || !onMirror(B) || onMirror(C) || Z.halfedgePanel(b, a) >= 0) continue;
      const std::vector<GVec3> quad{A, mirrored(C), B, C};
      if (table.classify(quad) < 0) continue;
      PanelFit fq, fp, fi;
      PlacementRef at, unused;
      if (!fitOfCorners(quad, cache, fq, at)) continue;
      if (!panelAdmissible(fq, g.options_) ||
          !cache.gridAdmissible(quad[at.anchorCorner], at.strut, at.placement, g.options_))
        continue;
      if (!fitOfCorners(Z.corners(p), cache, fp, unused) || !fitOfCorners({mirrored(C), B, A}, cache, fi, unused))
        continue;
      if (fp.cost + fi.cost - fq.cost >= 0) g.acrossPlane_.push_back(p);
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
      PanelFit fq, fp, ft;
      PlacementRef at, unused;
      if (!fitOfCorners(quad, cache, fq, at)) continue;
      if (!panelAdmissible(fq, g.options_) ||
          !cache.gridAdmissible(quad[at.anchorCorner], at.strut, at.placement, g.options_))
        continue;
      if (!fitOfCorners(Z.corners(p), cache, fp, unused) || !fitOfCorners(Z.corners(q), cache, ft, unused)) continue;
      const double saving = fp.cost + ft.cost - fq.cost;
      if (saving >= 0) candidates.push_back({saving, p, q, panelClass});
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
