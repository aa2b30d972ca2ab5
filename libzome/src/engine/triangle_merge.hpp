#pragma once
// The last step of a growth (private to the engine; GrowOptions::mergeTriangles, docs/engine.md,
// "Merging triangles"): two triangles of the model that share a strut and together form a panel
// of P (coplanar, and the quad without that strut is strictly convex with struts for edges) are
// replaced by that quad, where the quad passes the rules every placed panel passes (its cost
// samples and its grid within the distance bounds) and costs no more than the two. The fills cannot
// make most of these quads themselves: the two triangles come from different fills.
#include "zome/grower.hpp"

namespace zome {

class TriangleMerge {
public:
  /// Merges on a grower whose growth is done; returns the number of pairs merged. Deterministic:
  /// the pairs are taken by the cost they save (most first; ties by the triangles' ids), each
  /// triangle at most once.
  static int run(Grower& g);

private:
  /// Symmetry mode: the triangles with an edge on the mirror plane whose quad with their mirror
  /// image passes the same tests (Grower::mergedAcrossPlane); returns how many.
  static int mergeAcrossPlane(Grower& g);
};

}  // namespace zome
