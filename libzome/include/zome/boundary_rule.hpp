#pragma once
/// @file boundary_rule.hpp
/// Where the surface ends (docs/engine.md, "Where the surface ends"): which lattice points may
/// become nodes and which placed panels lie close enough to S. The one statement of the rule:
/// the fills and their lower bounds (SurfaceCache, optFill), the initial panels and the chain
/// ends of symmetry mode all call these.
#include "zome/events.hpp"
#include "zome/surface_query.hpp"

namespace zome {

struct GrowOptions;

/// The boundary rule for one lattice point that would become a node, given its projection:
/// PruneReason::None if admissible; Boundary if π lies on ∂S (the point is beside or past the
/// rim) farther than rimOverhang·b0, or at all when `rimAllowed` is false (the initial panel
/// starts away from the rim); Distance if π lies inside the rim farther than maxNodeDistance·b0.
PruneReason nodeVerdict(const SurfacePoint& sp, const GrowOptions& options, bool rimAllowed = true);

/// How a placed panel fits S: its §3.3 cost and the largest distance of its cost samples to S.
struct PanelFit {
  double cost = 0;
  double maxDistance = 0;  ///< world length
};

/// The finer grid of the panel distance rule: the report's samples (MetricsOptions::samplesPerEdge).
/// SurfaceCache::gridAdmissible() checks it (docs/engine.md, "Where the surface ends").
constexpr int kPanelGridSamples = 4;

/// The boundary rule for a whole panel on its cost samples: every one within maxPanelDistance·b0
/// of S. (Its finer grid: SurfaceCache::gridAdmissible.)
bool panelAdmissible(const PanelFit& fit, const GrowOptions& options);

/// Is π = `sp` in the band where the model may end: on ∂S or within kInteriorRimDistance · b0 of
/// it along S, or on a surface that cannot tell its rim distance (then every place may be)? A
/// failed fill there is the model's end, elsewhere a deadlock (Grower::atModelEnd, which adds
/// the mirror plane of symmetry mode).
bool inRimBand(const SurfacePoint& sp, const GrowOptions& options);

/// The tilt bound (degrees) for panels placed at an active node with projection `anchor`:
/// maxTiltDeg in the rim band, maxTiltInteriorDeg farther inside, where a fill must not fail
/// (85° everywhere lost more coverage than 85° inside only: docs/engine.md, "The tilt bound inside").
double tiltBoundDeg(const SurfacePoint& anchor, const GrowOptions& options);

/// A world distance beyond every limit above (nodes, rim overhang, panel samples, panel grid),
/// with a margin: a point farther from S is refused by each of them whatever its projection, so
/// the engine projects with SurfaceQuery::projectWithin(x, projectionLimit(options)).
double projectionLimit(const GrowOptions& options);

}  // namespace zome
