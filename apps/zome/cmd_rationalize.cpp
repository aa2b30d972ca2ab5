// zome rationalize INPUT -o MODEL.zome.json [...]: grow a Zome model over a disk-topology surface.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli.hpp"
#include "repair_options.hpp"
#include "zome/check.hpp"
#include "zome/error.hpp"
#include "zome/io/atomic_file.hpp"
#include "zome/io/model_json.hpp"
#include "zome/io/physical.hpp"
#include "zome/mesh_io.hpp"
#include "zome/parameters.hpp"
#include "zome/rationalize.hpp"

namespace zome::cli {

namespace {

std::atomic<bool> gInterrupted{false};
extern "C" void onInterrupt(int) { gInterrupted.store(true); }

// The progress line on stderr: rewritten in place on a terminal, one line per second otherwise.
class ProgressLine : public Observer {
public:
  explicit ProgressLine(bool quiet) : quiet_(quiet), tty_(isatty(2)) {}
  void progress(const ProgressEvent& e) override {
    if (quiet_) return;
    if (!tty_ && e.elapsed - last_ < 1.0) return;
    last_ = e.elapsed;
    char line[160];
    std::snprintf(line, sizeof line, "growing: %d faces, front %d, fixes %d, %.1f s", e.faces, e.frontSize, e.fixes,
                  e.elapsed);
    std::cerr << (tty_ ? "\r" : "") << line << (tty_ ? "   " : "\n") << std::flush;
    shown_ = true;
  }
  void finished(const ProgressEvent& e, const std::string& reason) override {
    if (quiet_) return;
    progress(e);
    if (tty_ && shown_) std::cerr << "\n";
    if (reason != "done") std::cerr << "zome: growth stopped early (" << reason << "): writing the partial model\n";
  }

private:
  bool quiet_, tty_;
  bool shown_ = false;
  double last_ = -1e9;
};

Eigen::Vector3d parsePoint(const std::string& flag, const std::string& text) {
  std::stringstream in(text);
  Eigen::Vector3d p;
  char c1 = 0, c2 = 0;
  if (!(in >> p.x() >> c1 >> p.y() >> c2 >> p.z()) || c1 != ',' || c2 != ',' || !in.eof() || !p.allFinite())
    throw OptionsError(flag + " expects three finite numbers X,Y,Z, got '" + text + "'");
  return p;
}

// --set NAME=VALUE,...: engine parameters by name (GrowOptions::set checks the names).
void applySettings(const std::string& list, GrowOptions& grow) {
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      throw OptionsError("--set expects NAME=VALUE items separated by commas, got '" + item + "'");
    grow.set(item.substr(0, eq), parseNumber(item.substr(eq + 1), "--set " + item.substr(0, eq)));
  }
}

// The dedicated flags of the parameter table (--faces, --alpha, ...): their help and ranges come
// from it; lengths (--height, --width) take a unit.
bool isLength(const Parameter& p) { return std::string(p.unit) == "m"; }

std::vector<OptionSpec> optionSpecs() {
  std::vector<OptionSpec> specs = {{"-o", "MODEL", "output model (.zome.json); required"}};
  for (const Parameter& p : parameters()) {
    if (!p.cliFlag) continue;
    std::string help = p.describe();
    if (isLength(p)) help += ", e.g. 1.4m, 80cm, 30in";
    specs.push_back({p.cliFlag, isLength(p) ? "LEN" : (p.kind == ParameterKind::Int ? "N" : "X"), help});
  }
  specs.push_back({"--seed-vertex", "I", "start at vertex I of the input (default: the harmonic centre)"});
  specs.push_back({"--seed", "X,Y,Z", "start at the surface point closest to X,Y,Z"});
  specs.push_back({"--report", "REPORT", "write the report (figures, parameters, error) as JSON"});
  specs.push_back({"--set", "K=V,...",
                   "engine parameters by name, e.g. maxNodeDistance=0.5,maxBranching=6 (known: " +
                       parameterNames(ParameterScope::Grow) + "; docs/engine.md)"});
  specs.push_back({"--quiet", "", "no progress line"});
  return specs;
}

}  // namespace

int runRationalize(int argc, char** argv) {
  const std::string usage =
            "zome rationalize INPUT -o MODEL.zome.json [--faces N | --scale L | --height LEN | --width LEN]\n"
            "                 [--seed-vertex I | --seed X,Y,Z]\n"
            "                 [--alpha A] [--max-depth D] [--tries K] [--threads T] [--time-limit S] [--report REPORT.json]\n"
            "                 [--cut auto | --cut-plane P,N | --cut-vertex I] [--component K] [--no-fill-holes] [--strict]\n\n"
            "Grows a Zome model over a disk-topology surface (harmonic advancing front with optimal segment\n"
            "fills, [Zimmer et al. 2014]). Ctrl-C or the time limit still writes a valid partial model.\n"
            "Exit 0 on success, 2 for bad options, 3 for an unusable input, 4 for anything else,\n"
            "5 when stopped early (Ctrl-C or --time-limit) after writing the valid partial model.\n"
            "An input that is not a disk is repaired by the documented steps (weld, drop, split, keep one\n"
            "component, fill holes, cut) and each step is printed ('input: ...'); docs/robustness.md.";
  std::vector<OptionSpec> specs = optionSpecs();
  for (auto& spec : repairOptionSpecs()) specs.push_back(spec);
  Args args(argc, argv, usage, specs, 1, 1);
  if (args.done()) return kOk;
  if (!args.ok()) return kUsage;
  const std::string input = args.positional()[0];
  const auto output = args.value("-o");
  if (!output || output->empty()) {
    error("missing -o MODEL.zome.json (where to write the model)");
    return kUsage;
  }

  RationalizeOptions opt;
  {
    int sizing = 0;
    for (const char* f : {"--faces", "--scale", "--height", "--width"}) sizing += args.has(f) ? 1 : 0;
    if (sizing > 1) throw OptionsError("--faces, --scale, --height and --width exclude each other: give one");
  }
  for (const Parameter& p : parameters()) {
    if (!p.cliFlag || !args.has(p.cliFlag)) continue;
    const double v = isLength(p) ? io::parseLengthMetres(*args.value(p.cliFlag), p.cliFlag)
                     : p.kind == ParameterKind::Int ? (double)*args.integer(p.cliFlag)
                                                    : *args.number(p.cliFlag);
    p.check(v, p.cliFlag, /*allowZero=*/false);  // an explicit 0 is no "not given"
    p.set(opt, v);
  }
  if (args.has("--seed-vertex") && args.has("--seed"))
    throw OptionsError("--seed-vertex and --seed exclude each other: give one");
  if (auto i = args.integer("--seed-vertex")) {
    if (*i < 0) throw OptionsError("--seed-vertex must be a vertex index >= 0, got " + *args.value("--seed-vertex"));
    opt.seedVertex = *i;
  }
  if (auto s = args.value("--seed")) opt.seedPoint = parsePoint("--seed", *s);
  if (auto s = args.value("--set")) applySettings(*s, opt.grow);
  opt.limits.cancel = &gInterrupted;
  opt.validate();

  const PrepareOptions repair = repairOptions(args);
  const PreparedSurface prepared = prepareSurface(readPolygonSoup(input), repair);
  if (!args.has("--quiet")) printRepairSteps(prepared, std::cout);
  const TriMesh& mesh = prepared.mesh;
  // --seed-vertex names a vertex of the file; a repaired mesh numbers its vertices differently,
  // so the seed becomes that vertex's position (the start is the surface point closest to it).
  if (opt.seedVertex && !prepared.unchanged()) {
    if (*opt.seedVertex >= (long)prepared.input.vertices)
      throw OptionsError("--seed-vertex " + std::to_string(*opt.seedVertex) + " is out of range (the file has " +
                         std::to_string(prepared.input.vertices) + " vertices)");
    const PolygonSoup soup = readPolygonSoup(input);
    opt.seedPoint = soup.points[(size_t)*opt.seedVertex];
    opt.seedVertex.reset();
    if (!opt.seedPoint->allFinite()) throw OptionsError("--seed-vertex: that vertex has a non-finite coordinate");
  }

  ProgressLine progress(args.has("--quiet"));
  gInterrupted.store(false);
  auto previous = std::signal(SIGINT, onInterrupt);
  RationalizeResult r;
  try {
    r = rationalize(mesh, opt, &progress);
  } catch (...) {
    std::signal(SIGINT, previous);
    throw;
  }
  std::signal(SIGINT, previous);

  if (r.model.panels.empty()) {
    error("no panel was grown (" + r.stats.stopReason + "): nothing written");
    return kFailure;
  }
  // Every grown model must pass the validator; one that does not is an engine bug.
  const CheckReport check = checkModel(r.model);
  r.report["check"] = check.toJson();
  r.report["input"] = prepared.toJson();
  {
    // A hole larger than a panel is covered by the model too: the validator accepts one rim only.
    int large = 0;
    for (size_t k = 0; k < prepared.holes.size(); ++k) {
      const bool larger = !prepared.holes[k].beforeCut && prepared.holes[k].area > r.b0World * r.b0World;
      r.report["input"]["holes_filled"][k]["larger_than_a_panel"] = larger;
      large += larger ? 1 : 0;
    }
    if (large && !args.has("--quiet"))
      std::cout << "input: " << large << " of the filled holes " << (large == 1 ? "is" : "are")
                << " larger than a panel (b0^2); the model covers " << (large == 1 ? "it" : "them")
                << " (a model has one rim)\n";
  }
  io::writeModel(r.model, *output);
  if (auto rp = args.value("--report")) io::writeFileAtomically(*rp, r.report.dump(2) + "\n");
  if (!check.ok()) {
    error("INTERNAL ERROR: the grown model fails the validator (" +
          (check.violations.empty() ? std::string("?") : check.violations.front().message) +
          "); it was written to " + *output + " for inspection. Please report this bug.");
    return kFailure;
  }

  const auto& rep = r.report;
  char line[400];
  std::snprintf(line, sizeof line,
                "%ld faces (%d triangles, %d quads, quad:tri %.2f), %d fixes, coverage %.1f%%, sheets %.2f, "
                "mean distance %.3f b0, %.1f s%s\n",
                rep["faces"].get<long>(), rep["triangles"].get<int>(), rep["quads"].get<int>(),
                rep["quadToTri"].get<double>(), rep["fixes"].get<int>(), 100.0 * r.metrics.coverage, r.metrics.sheets,
                r.metrics.meanDistance, rep["seconds"].get<double>(),
                r.stats.stopReason == "done" ? "" : (" (stopped: " + r.stats.stopReason + ")").c_str());
  std::cout << line;
  const io::PhysicalSize size = io::physicalSize(r.model);
  std::cout << "real size: " << io::formatMillimetres(size.widthMm()) << " wide x "
            << io::formatMillimetres(size.heightMm()) << " high x " << io::formatMillimetres(size.depthMm())
            << " deep (ball centres; b0 = " << io::formatMillimetres(size.b0Mm) << ")\n";
  // A partial model is valid but unfinished: a batch script must be able to tell it from a finished one.
  return r.stats.stopReason == "done" ? kOk : kStopped;
}

}  // namespace zome::cli
