#include "zome/grow_options.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/Dense>

#include "zome/error.hpp"

namespace zome {

const char* segmentKindName(SegmentKind k) { return k == SegmentKind::Convex ? "convex" : "concave"; }

const char* pruneReasonName(PruneReason r) {
  switch (r) {
    case PruneReason::None: return "none";
    case PruneReason::Cost: return "cost";
    case PruneReason::Arrival: return "arrival";
    case PruneReason::Orientation: return "orientation";
    case PruneReason::Intersection: return "intersection";
    case PruneReason::Slot: return "slot";
    case PruneReason::Strut: return "strut";
    case PruneReason::Topology: return "topology";
    case PruneReason::Boundary: return "boundary";
    case PruneReason::Budget: return "budget";
  }
  return "?";
}

namespace {
template <class T>
[[noreturn]] void bad(const char* field, T value, const char* range) {
  std::ostringstream s;
  s << "GrowOptions." << field << " = " << value << " is out of range (" << range << ")";
  throw OptionsError(s.str());
}
}  // namespace

void GrowOptions::validate() const {
  if (!(std::isfinite(b0World) && b0World > 0)) bad("b0World", b0World, "a finite world length > 0");
  if (!start.allFinite()) bad("start", "non-finite", "a finite point");
  if (!rotation.allFinite() || !(rotation * rotation.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-9) ||
      rotation.determinant() < 0)
    bad("rotation", "not a rotation", "a proper rotation matrix");
  if (!(alpha >= 0 && alpha <= 1)) bad("alpha", alpha, "0..1");
  if (costSamples < 1 || costSamples > 16) bad("costSamples", costSamples, "1..16");
  if (maxDepth < 1 || maxDepth > 8) bad("maxDepth", maxDepth, "1..8");
  if (maxBranching < 1) bad("maxBranching", maxBranching, ">= 1");
  if (fillBudget < 100) bad("fillBudget", fillBudget, ">= 100");
  if (!(maxTiltDeg > 0 && maxTiltDeg <= 180)) bad("maxTiltDeg", maxTiltDeg, "(0, 180]");
  if (!(maxNodeDistance > 0 && std::isfinite(maxNodeDistance))) bad("maxNodeDistance", maxNodeDistance, "> 0");
  if (!(rimOverhang >= 0 && std::isfinite(rimOverhang))) bad("rimOverhang", rimOverhang, ">= 0");
  if (maxRepairs < 0) bad("maxRepairs", maxRepairs, ">= 0");
  if (maxRepairLevel < 1) bad("maxRepairLevel", maxRepairLevel, ">= 1");
  if (maxAttemptsPerNode < 1) bad("maxAttemptsPerNode", maxAttemptsPerNode, ">= 1");
  if (maxPanels < 1) bad("maxPanels", maxPanels, ">= 1");
  if (threads < 0) bad("threads", threads, ">= 0");
  if (!(progressInterval >= 0 && std::isfinite(progressInterval))) bad("progressInterval", progressInterval, ">= 0");
}

nlohmann::json GrowOptions::toJson() const {
  return {{"b0World", b0World},
          {"start", {start.x(), start.y(), start.z()}},
          {"alpha", alpha},
          {"costSamples", costSamples},
          {"maxDepth", maxDepth},
          {"maxBranching", maxBranching},
          {"fillBudget", fillBudget},
          {"maxTiltDeg", maxTiltDeg},
          {"maxNodeDistance", maxNodeDistance},
          {"rimOverhang", rimOverhang},
          {"maxRepairs", maxRepairs},
          {"maxRepairLevel", maxRepairLevel},
          {"maxAttemptsPerNode", maxAttemptsPerNode},
          {"maxPanels", maxPanels}};
}

nlohmann::json GrowStats::toJson() const {
  nlohmann::json pr = nlohmann::json::object();
  for (int i = 1; i < kNumPruneReasons; ++i) pr[pruneReasonName((PruneReason)i)] = pruned[i];
  return {{"steps", steps},
          {"fills", fills},
          {"candidates", candidates},
          {"pruned", pr},
          {"budgetExhausted", budgetExhausted},
          {"deadlocks", deadlocks},
          {"repairs", repairs},
          {"panelsRemoved", panelsRemoved},
          {"finishedBoundary", finishedBoundary},
          {"finishedGivenUp", finishedGivenUp},
          {"costEvaluations", costEvaluations},
          {"projections", projections},
          {"seconds", seconds},
          {"stopReason", stopReason}};
}

}  // namespace zome
