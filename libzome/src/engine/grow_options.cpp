#include "zome/grow_options.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/Dense>

#include "zome/error.hpp"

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

namespace {
// One table for set() and settableNames(): name, pointer to a double field or to an int/long field.
struct Field {
  const char* name;
  double GrowOptions::*real;
  int GrowOptions::*integer;
  long GrowOptions::*wide;
};
const Field kFields[] = {
    {"alpha", &GrowOptions::alpha, nullptr, nullptr},
    {"costSamples", nullptr, &GrowOptions::costSamples, nullptr},
    {"maxDepth", nullptr, &GrowOptions::maxDepth, nullptr},
    {"maxBranching", nullptr, &GrowOptions::maxBranching, nullptr},
    {"fillBudget", nullptr, nullptr, &GrowOptions::fillBudget},
    {"maxTiltDeg", &GrowOptions::maxTiltDeg, nullptr, nullptr},
    {"maxNodeDistance", &GrowOptions::maxNodeDistance, nullptr, nullptr},
    {"rimOverhang", &GrowOptions::rimOverhang, nullptr, nullptr},
    {"maxRepairs", nullptr, &GrowOptions::maxRepairs, nullptr},
    {"maxRepairLevel", nullptr, &GrowOptions::maxRepairLevel, nullptr},
    {"maxAttemptsPerNode", nullptr, &GrowOptions::maxAttemptsPerNode, nullptr},
    {"maxPanels", nullptr, &GrowOptions::maxPanels, nullptr},
};
}  // namespace

void GrowOptions::set(const std::string& name, double value) {
  for (const Field& f : kFields) {
    if (name != f.name) continue;
    if (f.real) {
      this->*f.real = value;
      return;
    }
    if (std::isfinite(value) && std::fabs(value) >= 1e15) bad(f.name, value, "an integer below 1e15");
    if (!(std::isfinite(value) && value == std::floor(value))) {
      std::ostringstream s;
      s << "GrowOptions." << name << " must be an integer, got " << value;
      throw OptionsError(s.str());
    }
    if (f.integer) {
      if (std::fabs(value) > 2e9) bad(f.name, value, "an int");
      this->*f.integer = (int)value;
    } else {
      this->*f.wide = (long)value;
    }
    return;
  }
  std::string names;
  for (const Field& f : kFields) names += (names.empty() ? "" : ", ") + std::string(f.name);
  throw OptionsError("unknown engine parameter '" + name + "' (known: " + names + ")");
}

const std::vector<std::string>& GrowOptions::settableNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Field& f : kFields) n.push_back(f.name);
    return n;
  }();
  return names;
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
          {"finishedInterior", finishedInterior},
          {"finishedGivenUp", finishedGivenUp},
          {"costEvaluations", costEvaluations},
          {"projections", projections},
          {"seconds", seconds},
          {"stopReason", stopReason}};
}

}  // namespace zome
