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

}  // namespace

nlohmann::json FacesCorrection::toJson(bool withTime) const {
  nlohmann::json j = {{"targetFaces", targetFaces}, {"tolerance", tolerance},
                      {"firstB0", firstB0},         {"firstFaces", firstFaces},
                      {"b0", b0},                   {"faces", faces},
                      {"secondFinished", secondFinished}, {"kept", kept == 0 ? "first" : "second"}};
  if (withTime) {
    j["firstSeconds"] = firstSeconds;
    j["secondSeconds"] = secondSeconds;
  }
  return j;
}

std::optional<double> facesCorrectionB0(const RationalizeOptions& o, const RationalizeResult& first, double b0) {
  if (!o.scaleFromFaces() || !(o.facesTolerance > 0)) return std::nullopt;
  if (first.stats.stopReason != StopReason::Done) return std::nullopt;
  const double n = o.targetFaces();
  const long faces = facesOf(first);
  if (faces <= 0 || std::abs(faces - n) <= o.facesTolerance * n) return std::nullopt;
  // The count law's exponent: faces ∝ b0^−facesExponent near this scale.
  const double corrected = b0 * std::pow(faces / n, 1.0 / o.facesExponent);
  if (!(corrected > 0) || !std::isfinite(corrected)) return std::nullopt;
  return corrected;
}

std::optional<RationalizeOptions> facesCorrectionOptions(const RationalizeOptions& options,
                                                         const RationalizeResult& first, double b0) {
  RationalizeOptions o = options;
  // A checkpoint holds one growth: the second keeps its own beside it (FILE.growth1), named by
  // the corrected b0 too, and a resume continues it once the first growth is replayed to its end.
  CheckpointOptions& ck = o.checkpoint;
  if (!ck.path.empty()) {
    char text[64];
    std::snprintf(text, sizeof text, "%a", b0);
    ck.path += kSecondGrowthCheckpointSuffix;
    ck.inputIdentity += std::string(" (faces correction, b0 ") + text + ")";
  }
  if (!ck.resumeFrom.empty()) {
    const std::string second = ck.resumeFrom + kSecondGrowthCheckpointSuffix;
    ck.resumeFrom = std::ifstream(second).good() ? second : std::string();
  }
  if (o.limits.timeLimitSeconds > 0) {
    const double left = o.limits.timeLimitSeconds - runSeconds(first);
    if (!(left > 0)) return std::nullopt;
    o.limits.timeLimitSeconds = left;
  }
  return o;
}

FacesCorrection chooseFacesCorrection(const RationalizeOptions& options, const RationalizeResult& first,
                                      const RationalizeResult& second) {
  FacesCorrection c;
  c.targetFaces = options.targetFaces();
  c.tolerance = options.facesTolerance;
  c.firstB0 = first.b0World;
  c.firstFaces = facesOf(first);
  c.b0 = second.b0World;
  c.faces = facesOf(second);
  c.secondFinished = second.stats.stopReason == StopReason::Done;
  c.firstSeconds = runSeconds(first);
  c.secondSeconds = runSeconds(second);
  // A partial model (a time limit stopped the second growth) never replaces a whole one.
  c.kept = c.secondFinished && std::abs(c.faces - c.targetFaces) < std::abs(c.firstFaces - c.targetFaces) ? 1 : 0;
  return c;
}

void addFacesCorrection(RationalizeResult& result, const FacesCorrection& c) {
  result.facesCorrection = c;
  result.report["facesCorrection"] = c.toJson(true);
  result.report["seconds"] = c.firstSeconds + c.secondSeconds;
  result.model.extra["facesCorrection"] = c.toJson(false);
}

}  // namespace zome
