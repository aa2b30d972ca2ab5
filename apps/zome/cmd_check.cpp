// `zome check`: the validator. Reads a .zome.json model, prints its figures and every violation of
// the exact rules (libzome checkModel), exits 0 if the model is valid and 1 if it is not.
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "zome/check.hpp"
#include "zome/io/model_json.hpp"
#include "zome/lattice.hpp"
#include "zome/mesh_io.hpp"
#include "zome/metrics.hpp"

namespace zome::cli {

int runCheck(int argc, char** argv) {
  Args args(argc, argv, "zome check MODEL.zome.json [--surface INPUT] [--json] [--max-violations N]",
            {{"--surface", "INPUT", "also measure the model against this surface (distances in b0, normals, coverage)"},
             {"--json", "", "print the report as one JSON object instead of text (default: text)"},
             {"--max-violations", "N", "violations listed per kind; the rest are counted (default 20)"}},
            1, 1);
  if (args.done()) return kOk;
  if (!args.ok()) return kUsage;
  CheckOptions options;
  if (auto n = args.integer("--max-violations")) {
    if (*n < 1) throw OptionsError("--max-violations must be at least 1 (got " + std::to_string(*n) + ")");
    options.maxPerKind = (size_t)*n;
  }
  constexpr double kSheetsWarning = 1.2;
  const std::string path = args.positional()[0];
  const ZomeModel model = io::readModel(path);
  const CheckReport report = checkModel(model, options);
  std::optional<ErrorMetrics> metrics;
  if (auto surface = args.value("--surface")) {
    const TriMesh mesh = readSurface(*surface);
    metrics = measureModel(model, mesh, model.transform.scale * Lattice::b0Length());
  }

  if (args.has("--json")) {
    nlohmann::json j = report.toJson();
    j["model"] = path;
    if (metrics) j["surface"] = metrics->toJson();
    std::cout << j.dump(2) << "\n";
    return report.ok() ? kOk : kInvalid;
  }
  std::cout << "model " << path << "\n" << report.stats.toText() << "\n";
  if (metrics) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "distance mean/rms/max %.3f/%.3f/%.3f b0, normal deviation mean %.1f deg (max %.1f), coverage %.1f%%, "
                  "sheets %.2f",
                  metrics->meanDistance, metrics->rmsDistance, metrics->maxDistance, metrics->meanNormalDeviationDeg,
                  metrics->maxNormalDeviationDeg, 100.0 * metrics->coverage, metrics->sheets);
    std::cout << line << "\n";
    // Not a violation (a measured figure, not an exact property), but a model that lies over the
    // surface more than once is rarely what was meant.
    if (metrics->sheets > kSheetsWarning)
      std::cout << "warning: sheets " << metrics->sheets << " > " << kSheetsWarning
                << ": the model lies over the surface more than once (grown over itself)\n";
  }
  for (const Violation& v : report.violations) std::cout << "violation: " << v.kind << ": " << v.message << "\n";
  for (const auto& [kind, count] : report.counts)
    if (count > options.maxPerKind)
      std::cout << "violation: " << kind << ": ... and " << (count - options.maxPerKind) << " more not listed\n";
  if (report.ok()) {
    std::cout << "valid\n";
    return kOk;
  }
  std::string summary;
  for (const auto& [kind, count] : report.counts) summary += (summary.empty() ? "" : ", ") + kind + " " + std::to_string(count);
  std::cout << "invalid: " << report.total() << " violation" << (report.total() == 1 ? "" : "s") << " (" << summary
            << ")\n";
  return kInvalid;
}

}  // namespace zome::cli
