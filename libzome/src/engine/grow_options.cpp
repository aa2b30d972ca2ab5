#include "zome/grow_options.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/Dense>

#include "zome/error.hpp"
#include "zome/parameters.hpp"

namespace zome {

const char* segmentKindName(SegmentKind k) { return k == SegmentKind::Convex ? "convex" : "concave"; }

const char* segmentRuleName(SegmentRule r) {
  switch (r) {
    case SegmentRule::Convex: return "convex";
    case SegmentRule::ConvexBesideConcave: return "convex-beside-concave";
    case SegmentRule::Concave: return "concave";
  }
  return "?";
}

const char* collisionKindName(Collision::Kind k) {
  switch (k) {
    case Collision::Kind::None: return "none";
    case Collision::Kind::Panel: return "panel";
    case Collision::Kind::Node: return "node";
    case Collision::Kind::Strut: return "strut";
  }
  return "?";
}

const char* cutReasonName(CutReason r) {
  switch (r) {
    case CutReason::Cost: return "cost";
    case CutReason::Branching: return "branching";
    case CutReason::Budget: return "budget";
    case CutReason::Bound: return "bound";
  }
  return "?";
}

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
    case PruneReason::Overlap: return "overlap";
    case PruneReason::Distance: return "distance";
    case PruneReason::Bound: return "bound";
    case PruneReason::Repeat: return "repeat";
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
  for (const Parameter& p : parameters())
    if (p.scope == ParameterScope::Grow) p.check(p.get(*this), std::string("GrowOptions.") + p.name);
}

nlohmann::json GrowOptions::toJson() const {
  nlohmann::json j = {{"b0World", b0World}, {"start", {start.x(), start.y(), start.z()}}};
  for (const Parameter& p : parameters())
    if (p.scope == ParameterScope::Grow && p.inJson) j[p.name] = p.json(*this);
  return j;
}

void GrowOptions::set(const std::string& name, double value) {
  const Parameter* p = findParameter(name);
  if (!p || p->scope != ParameterScope::Grow)
    throw OptionsError("unknown engine parameter '" + name + "' (known: " + parameterNames(ParameterScope::Grow) + ")");
  p->set(*this, value);
}

const std::vector<std::string>& GrowOptions::settableNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Parameter& p : parameters())
      if (p.scope == ParameterScope::Grow) n.push_back(p.name);
    return n;
  }();
  return names;
}

const char* stopReasonName(StopReason r) {
  switch (r) {
    case StopReason::Running: return "";
    case StopReason::Done: return "done";
    case StopReason::TimeLimit: return "time limit";
    case StopReason::StepLimit: return "step limit";
    case StopReason::Cancelled: return "cancelled";
  }
  return "";
}

const char* deadlockKindName(DeadlockKind k) {
  switch (k) {
    case DeadlockKind::NoFirstPanel: return "no first panel";
    case DeadlockKind::Exhausted: return "exhausted";
    case DeadlockKind::Budget: return "budget";
  }
  return "";
}

nlohmann::json GrowStats::Improvement::toJson() const {
  return {{"attempts", attempts},       {"kept", kept},
          {"holesBefore", holesBefore}, {"holesAfter", holesAfter},
          {"costBefore", costBefore},   {"costAfter", costAfter},
          {"maxDistanceBefore", maxDistanceBefore}, {"maxDistanceAfter", maxDistanceAfter},
          {"seconds", seconds}};
}

nlohmann::json GrowStats::toJson() const {
  nlohmann::json pr = nlohmann::json::object();
  for (int i = 1; i < kNumPruneReasons; ++i) pr[pruneReasonName((PruneReason)i)] = pruned[i];
  nlohmann::json kinds = nlohmann::json::object();
  for (int i = 0; i < kNumDeadlockKinds; ++i) kinds[deadlockKindName((DeadlockKind)i)] = deadlockKinds[i];
  return {{"steps", steps},
          {"fills", fills},
          {"candidates", candidates},
          {"pruned", pr},
          {"budgetExhausted", budgetExhausted},
          {"branchingCut", branchingCut},
          {"deadlocks", deadlocks},
          {"deadlockKinds", kinds},
          {"repairs", repairs},
          {"panelsRemoved", panelsRemoved},
          {"finishedBoundary", finishedBoundary},
          {"finishedInterior", finishedInterior},
          {"openHoles", openHoles},
          {"finishedGivenUp", finishedGivenUp},
          {"improvement", improvement.toJson()},
          {"trianglesMerged", trianglesMerged},
          {"trianglesMergedAcrossPlane", trianglesMergedAcrossPlane},
          {"costEvaluations", costEvaluations},
          {"projections", projections},
          {"seconds", seconds},
          {"stopReason", stopReasonName(stopReason)}};
}

}  // namespace zome
