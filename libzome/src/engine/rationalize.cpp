#include "zome/rationalize.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <sstream>

#include "zome/error.hpp"
#include "zome/parameters.hpp"
#include "zome/session.hpp"

namespace zome {

void RationalizeOptions::validate() const {
  for (const Parameter& p : parameters())
    if (p.scope == ParameterScope::Run) p.check(p.get(*this));
  const int sizes = (faces > 0) + (scale > 0) + (heightMetres > 0) + (widthMetres > 0);
  if (sizes > 1)
    throw OptionsError("faces, scale, heightMetres and widthMetres exclude each other: give one (--faces N, --scale L, "
                       "--height LEN or --width LEN)");
  if (seedVertex && *seedVertex < 0)
    throw OptionsError("seedVertex = " + std::to_string(*seedVertex) + " is out of range (a vertex index >= 0)");
  if (seedVertex && seedPoint) throw OptionsError("seedVertex and seedPoint were both given: choose one");
  if (seedPoint && !seedPoint->allFinite()) throw OptionsError("seedPoint is not a finite point");
  symmetry.validate();
  checkpoint.validate();
  // Validate the engine parameters with a placeholder scale (the real one is derived later).
  GrowOptions g = grow;
  g.b0World = 1.0;
  g.validate();
}

nlohmann::json RationalizeOptions::toJson() const {
  nlohmann::json j = nlohmann::json::object();
  for (const Parameter& p : parameters())
    if (p.scope == ParameterScope::Run && p.inJson) j[p.name] = p.json(*this);
  if (heightMetres > 0) j["heightMetres"] = heightMetres;
  if (widthMetres > 0) j["widthMetres"] = widthMetres;
  if (seedVertex) j["seedVertex"] = *seedVertex;
  if (seedPoint) j["seedPoint"] = {seedPoint->x(), seedPoint->y(), seedPoint->z()};
  return j;
}

Eigen::Matrix3d tryRotation(int k) {
  // Try 0 keeps the given orientation; the others turn the lattice about a fixed axis that is no
  // symmetry axis of the node, by multiples of 0.7 rad (never a multiple of 2π), so no try is a
  // symmetric image of another.
  if (k == 0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(0.7 * k, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
}

double tryScore(const ErrorMetrics& m, double interiorShare) {
  // One percent of coverage is worth 0.04 b0 of mean distance, or holes at a fifth of the nodes
  // (holes cost less than coverage: most are small; but of two tries that cover as well, the one
  // without them wins: docs/engine.md, "One try or two").
  return m.coverage - 0.25 * m.meanDistance - 0.05 * interiorShare;
}

int bestTry(const std::vector<TryRank>& tries) {
  auto best = [&](bool onTargetOnly, double atLeast) {
    int k = -1;
    for (int i = 0; i < (int)tries.size(); ++i) {
      const TryRank& t = tries[i];
      if (!t.grown || (onTargetOnly && !t.onTarget) || !(t.score >= atLeast)) continue;
      if (k < 0 || t.score > tries[k].score) k = i;
    }
    return k;
  };
  const int top = best(false, -std::numeric_limits<double>::infinity());
  if (top < 0) return -1;
  const int onTarget = best(true, tries[top].score - kOnTargetScoreSlack);
  return onTarget >= 0 ? onTarget : top;
}

RationalizeResult rationalize(const TriMesh& input, const RationalizeOptions& options, Observer* observer) {
  auto session = std::make_unique<Session>(input, options);
  removeStaleGrowthCheckpoints(options);
  // No snapshots: nobody reads them here, and each costs a copy of the model.
  RationalizeResult kept = session->start(options, observer, false)->finish();
  // `faces` whose count missed: again at a corrected b0, the closest count kept.
  FacesCorrection c = startFacesCorrection(options, kept);
  while (std::unique_ptr<Session> again = session->facesCorrection(c, options)) {
    session = std::move(again);  // each growth has a surface of its own: the peak memory stays one session's
    const std::optional<RationalizeOptions> o = facesCorrectionOptions(options, c, session->b0World());
    if (!o) break;
    Observer* next = options.onFacesCorrection ? options.onFacesCorrection(*o) : observer;
    RationalizeResult r;
    try {
      r = session->start(*o, next, false)->finish();
    } catch (const InputError& e) {
      c.addFailure(session->b0World(), e.what());  // the whole models before it stay
      break;
    }
    if (c.add(r)) kept = std::move(r);
  }
  if (c.growths.size() > 1) addFacesCorrection(kept, c);
  return kept;
}

}  // namespace zome
