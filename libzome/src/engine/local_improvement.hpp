#pragma once
// Local improvement after the growth (private to the engine; GrowOptions::improveRounds,
// docs/engine.md, "Local improvement"): the paper's §7.1 future work. Each round visits the worst
// places of the finished model (runs of hole nodes on the front first, then the costliest
// panels), peels the panels around one (radius 1×, 2×, … improveLevels × the longest strut
// there, as §3.6's repair), lets the growth refill the gap and keeps the change only where the
// model gets better (ModelScore::betterThan); otherwise the grower's whole state is restored, so
// a rejected attempt leaves no trace but its time.
#include <functional>
#include <vector>

#include "zome/grower.hpp"

namespace zome {

/// The grower's own figures of a model, the ones an improvement must not make worse.
struct ModelScore {
  int holes = 0;            ///< front nodes where the model does not end (Grower::atModelEnd)
  double cost = 0;          ///< Σ of the panels' §3.3 energies (the fills' objective without penalties)
  double maxDistance = 0;   ///< largest cost-sample distance to S over the panels, in b0
  double area = 0;          ///< Σ panel areas (lattice units²)
  /// Never a larger distance. Fewer holes with no less area (a front that retreats has fewer
  /// nodes, not less hole), or as many holes with a lower cost and at most kAreaSlack less area
  /// (a flatter refill may cover the same surface with a little less panel area; a model that
  /// retreats from the surface is cheaper, not better).
  bool betterThan(const ModelScore& o) const;
  static constexpr double kAreaSlack = 0.002;
};

class LocalImprovement {
public:
  /// Runs g.options().improveRounds rounds on a grower whose growth is done, within `limits`
  /// (measured from `t0`). Fills g.stats_.improvement. Returns the limit that stopped it
  /// (Cancelled, TimeLimit; the model is then the last kept state) or Running if none did.
  static StopReason run(Grower& g, const RunLimits& limits, double t0);
  /// The score of g's current model.
  static ModelScore score(Grower& g);

private:
  struct Snapshot;
  // Peels up to maxPanels panels within `radius` of `centres`, reopens the front around and
  // regrows. True if the regrowth ended (the model is then complete again); `stopped` receives
  // the limit that cut it (interruption(), Grower::interruption's verdict).
  static bool attempt(Grower& g, const std::vector<GVec3>& centres, double radius, int maxPanels,
                      const std::function<StopReason()>& interruption, StopReason& stopped);
};

}  // namespace zome
