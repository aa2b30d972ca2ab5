#include "zome/boundary_rule.hpp"

#include <algorithm>
#include <cmath>

#include "zome/grow_options.hpp"

namespace zome {

PruneReason nodeVerdict(const SurfacePoint& sp, const GrowOptions& o, bool rimAllowed) {
  if (sp.onBoundary)
    return rimAllowed && sp.distance <= o.rimOverhang * o.b0World ? PruneReason::None : PruneReason::Boundary;
  return sp.distance <= o.maxNodeDistance * o.b0World ? PruneReason::None : PruneReason::Distance;
}

bool panelAdmissible(const PanelFit& fit, const GrowOptions& o) {
  return fit.maxDistance <= o.maxPanelDistance * o.b0World;
}

bool inRimBand(const SurfacePoint& sp, const GrowOptions& o) {
  return sp.onBoundary || !std::isfinite(sp.rimDistance) || sp.rimDistance <= kInteriorRimDistance * o.b0World;
}

double tiltBoundDeg(const SurfacePoint& anchor, const GrowOptions& o) {
  return inRimBand(anchor, o) ? o.maxTiltDeg : o.maxTiltInteriorDeg;
}

double projectionLimit(const GrowOptions& o) {
  return 1.01 * std::max({o.maxNodeDistance, o.rimOverhang, o.maxPanelDistance, o.maxPanelGridDistance}) * o.b0World;
}

}  // namespace zome
