#include "zome/faces_correction.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "zome/rationalize.hpp"

namespace zome {

namespace {

long facesOf(const RationalizeResult& r) { return (long)r.model.panels.size(); }
double runSeconds(const RationalizeResult& r) { return r.report.is_object() ? r.report.value("seconds", 0.0) : 0.0; }

FacesGrowth growthOf(const RationalizeResult& r) {
  FacesGrowth g;
  g.b0 = r.b0World;
  g.faces = facesOf(r);
  g.finished = r.stats.stopReason == StopReason::Done;
  g.steps = r.stats.steps;
  g.seconds = runSeconds(r);
  return g;
}

const char* ordinal(int k) {
  static const char* const names[] = {"first", "second", "third"};
  static_assert(sizeof names / sizeof names[0] == kMaxFacesGrowths, "one name per growth");
  return k >= 0 && k < kMaxFacesGrowths ? names[k] : "?";
}

// The local slope of count against b0 (log-log) is held within these (measured on the corrected
// benchmark rows: 1.1 to 4).
constexpr double kMinSlope = 1, kMaxSlope = 4;
// One correction changes b0 by at most this factor either way. The law misses by −27 … +28 % on
// the benchmark (a b0 change of about ±15 %); a count far off says the growth stopped at a feature
// (a thin neck, a slit), not that the scale is wrong, and a b0 a tenth as large would grow a
// hundred times the panels over the whole surface.
constexpr double kMaxB0Step = 2;

}  // namespace

std::string facesGrowthCheckpointSuffix(int k) { return ".growth" + std::to_string(k); }

bool FacesCorrection::stopped() const {
  return std::any_of(growths.begin(), growths.end(), [](const FacesGrowth& g) { return !g.finished && g.error.empty(); });
}

void FacesCorrection::addFailure(double b0, const std::string& what) {
  FacesGrowth g;
  g.b0 = b0;
  g.error = what;
  growths.push_back(g);
}

bool FacesCorrection::add(const RationalizeResult& next) {
  growths.push_back(growthOf(next));
  const FacesGrowth& g = growths.back();
  // A partial model (a limit stopped the growth) never replaces a whole one; a tie keeps the earlier.
  if (!g.finished || !(std::abs(g.faces - targetFaces) < std::abs(growths[kept].faces - targetFaces))) return false;
  kept = (int)growths.size() - 1;
  return true;
}

std::string FacesCorrection::summary() const {
  if (growths.empty()) return std::string();
  auto error = [&](const FacesGrowth& g) { return 100.0 * (g.faces / targetFaces - 1); };
  char text[160];
  std::snprintf(text, sizeof text, "%ld faces of %g at first (%+.1f %%, b0 %.4g)", first().faces, targetFaces,
                error(first()), first().b0);
  std::string s = text;
  for (size_t k = 1; k < growths.size(); ++k) {
    const FacesGrowth& g = growths[k];
    std::snprintf(text, sizeof text, ", %s at b0 %.4g: ", k == 1 ? "grown again" : "then", g.b0);
    s += text;
    if (!g.error.empty()) {
      s += "could not grow (" + g.error + ")";
      continue;
    }
    std::snprintf(text, sizeof text, "%ld faces (%+.1f %%%s)", g.faces, error(g), g.finished ? "" : ", stopped early");
    s += text;
  }
  return s + "; kept the " + ordinal(kept);
}

nlohmann::json FacesCorrection::toJson(bool withTime) const {
  nlohmann::json j = {{"targetFaces", targetFaces}, {"tolerance", tolerance}, {"kept", ordinal(kept)},
                      {"orientation", orientation}};
  if (!growths.empty()) {
    j["firstB0"] = growths[0].b0;
    j["firstFaces"] = growths[0].faces;
    if (withTime) j["firstSeconds"] = growths[0].seconds;
  }
  if (growths.size() > 1) {
    j["b0"] = growths[1].b0;
    j["faces"] = growths[1].faces;
    j["secondFinished"] = growths[1].finished;
    if (withTime) j["secondSeconds"] = growths[1].seconds;
  }
  nlohmann::json list = nlohmann::json::array();
  for (const FacesGrowth& g : growths) {
    nlohmann::json e = {{"b0", g.b0}, {"faces", g.faces}, {"finished", g.finished}, {"steps", g.steps}};
    if (withTime) e["seconds"] = g.seconds;
    if (!g.error.empty()) e["error"] = g.error;
    list.push_back(e);
  }
  j["growths"] = list;
  return j;
}

bool facesWithinTolerance(const RationalizeOptions& o, long faces) {
  if (!o.scaleFromFaces() || !(o.facesTolerance > 0)) return false;
  const double n = o.targetFaces();
  return std::abs(faces - n) <= o.facesTolerance * n;
}

FacesCorrection startFacesCorrection(const RationalizeOptions& options, const RationalizeResult& first) {
  FacesCorrection c;
  c.targetFaces = options.targetFaces();
  c.tolerance = options.facesTolerance;
  c.growths.push_back(growthOf(first));
  c.orientation = options.orientation + first.chosenTry;
  return c;
}

std::optional<double> nextFacesB0(const RationalizeOptions& o, const FacesCorrection& sofar) {
  if (!o.scaleFromFaces() || !(o.facesTolerance > 0) || sofar.growths.empty()) return std::nullopt;
  if ((int)sofar.growths.size() >= kMaxFacesGrowths || !sofar.last().finished) return std::nullopt;
  const double n = o.targetFaces();
  const FacesGrowth& best = sofar.growths[sofar.kept];
  if (best.faces <= 0 || facesWithinTolerance(o, best.faces)) return std::nullopt;
  // faces ∝ b0^−slope near this scale: the law's exponent, or the line through the last two counts.
  double slope = o.facesExponent;
  if (sofar.growths.size() >= 2) {
    const FacesGrowth& a = sofar.growths[sofar.growths.size() - 2];
    const FacesGrowth& b = sofar.last();
    const double s = std::log((double)a.faces / b.faces) / std::log(b.b0 / a.b0);
    slope = std::isfinite(s) ? std::clamp(s, kMinSlope, kMaxSlope) : o.facesExponent;
  }
  const double corrected = best.b0 * std::clamp(std::pow(best.faces / n, 1.0 / slope), 1 / kMaxB0Step, kMaxB0Step);
  if (!(corrected > 0) || !std::isfinite(corrected)) return std::nullopt;
  for (const FacesGrowth& g : sofar.growths)
    if (g.b0 == corrected) return std::nullopt;  // nothing new to learn
  return corrected;
}

std::optional<RationalizeOptions> facesCorrectionOptions(const RationalizeOptions& options,
                                                         const FacesCorrection& sofar, double b0) {
  RationalizeOptions o = options;
  const int k = (int)sofar.growths.size();
  // The orientation whose count was measured, alone: another one at the same b0 may give a count
  // 30 % away, which would undo the correction (and it halves the CPU of two tries).
  o.tries = 1;
  o.orientation = sofar.orientation;
  // A checkpoint holds one growth: each further one keeps its own beside it (FILE.growthK), named
  // by its b0 too, and a resume continues it once the growths before are replayed to their end.
  CheckpointOptions& ck = o.checkpoint;
  if (!ck.path.empty()) {
    char text[64];
    std::snprintf(text, sizeof text, "%a", b0);
    ck.path += facesGrowthCheckpointSuffix(k);
    ck.inputIdentity += " (faces correction " + std::to_string(k) + ", b0 " + text + ")";
  }
  if (!ck.resumeFrom.empty()) {
    const std::string mine = ck.resumeFrom + facesGrowthCheckpointSuffix(k);
    ck.resumeFrom = std::ifstream(mine).good() ? mine : std::string();
  }
  if (o.limits.timeLimitSeconds > 0) {
    double spent = 0;
    for (const FacesGrowth& g : sofar.growths) spent += g.seconds;
    const double left = o.limits.timeLimitSeconds - spent;
    if (!(left > 0)) return std::nullopt;
    o.limits.timeLimitSeconds = left;
  }
  return o;
}

void removeStaleGrowthCheckpoints(const RationalizeOptions& options) {
  const CheckpointOptions& ck = options.checkpoint;
  if (ck.path.empty() || !ck.resumeFrom.empty()) return;
  for (int k = 1; k < kMaxFacesGrowths; ++k) std::remove((ck.path + facesGrowthCheckpointSuffix(k)).c_str());
}

void addFacesCorrection(RationalizeResult& result, const FacesCorrection& c) {
  result.facesCorrection = c;
  result.report["facesCorrection"] = c.toJson(true);
  double seconds = 0;
  for (const FacesGrowth& g : c.growths) seconds += g.seconds;
  result.report["seconds"] = seconds;
  result.model.extra["facesCorrection"] = c.toJson(false);
}

}  // namespace zome
