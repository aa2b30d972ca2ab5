// zome rationalize INPUT -o MODEL.zome.json [...]: grow a Zome model over a disk-topology surface.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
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
#include "zome/observer_fan.hpp"
#include "zome/parameters.hpp"
#include "zome/prepare_input.hpp"
#include "zome/rationalize.hpp"
#include "zome/trace.hpp"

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
    if (reason == "done") return;
    if (growth_ > 0)
      std::cerr << "zome: growth " << growth_ + 1 << " of the faces correction stopped early (" << reason
                << "): keeping the closest whole model\n";
    else
      std::cerr << "zome: growth stopped early (" << reason << "): writing the partial model\n";
  }
  /// What follows is the next growth of a faces correction.
  void nextGrowth() {
    ++growth_;
    last_ = -1e9;
  }

private:
  bool quiet_, tty_;
  int growth_ = 0;  // 0: the first growth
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

// --symmetry PX,PY,PZ,NX,NY,NZ: a point of the plane and its normal.
SymmetryPlane parsePlane(const std::string& text) {
  std::stringstream in(text);
  std::string item;
  std::vector<double> v;
  while (std::getline(in, item, ',')) v.push_back(parseNumber(item, "--symmetry"));
  if (v.size() != 6)
    throw OptionsError("--symmetry expects six numbers PX,PY,PZ,NX,NY,NZ (a point and a normal) or 'auto', got '" + text +
                       "'");
  SymmetryPlane p;
  p.point = {v[0], v[1], v[2]};
  p.normal = {v[3], v[4], v[5]};
  if (!(p.normal.norm() > 0)) throw OptionsError("--symmetry: the normal NX,NY,NZ must not be the zero vector");
  p.normal.normalize();
  return p;
}

// The run-level parameters of the table that have no flag of their own: `--set` takes them too.
std::string runSettableNames() {
  std::string names;
  for (const Parameter& p : parameters())
    if (p.scope == ParameterScope::Run && !p.cliFlag) names += std::string(names.empty() ? "" : ", ") + p.name;
  return names;
}

// --set NAME=VALUE,...: engine parameters by name, and the run-level ones without a flag (e.g. the
// panel count law's facesScale); a run-level one with a flag is refused with the flag's name, so
// that a value is given one way.
void applySettings(const std::string& list, RationalizeOptions& opt) {
  for (const auto& [name, value] : parseSettings(list)) {
    const Parameter* p = findParameter(name);
    if (!p)
      throw OptionsError("unknown parameter '" + name + "' (known: " + parameterNames(ParameterScope::Grow) + ", " +
                         runSettableNames() + ")");
    if (p->scope == ParameterScope::Run && p->cliFlag) throw OptionsError("--set " + name + ": give it as " + p->cliFlag);
    setParameter(opt, name, value);  // an engine parameter goes to opt.grow
  }
}

// --trace T.jsonl: one recorder per try, each streaming to its own part file; the chosen try's
// file becomes T.jsonl (the trace must describe the model that is written), the others go. A
// faces correction grows again: nextGrowth() gives each growth part files of its own, and the
// kept growth's chosen try becomes the file.
class TraceFiles {
public:
  TraceFiles(const std::string& path, int tries) : path_(path) { open(tries); }
  ~TraceFiles() { discard(); }
  /// Try k of the growth opened last.
  TraceRecorder* recorder(int k) { return recorders_[firstOfGrowth_.back() + k].get(); }
  void nextGrowth(int tries) {
    for (size_t i = firstOfGrowth_.back(); i < recorders_.size(); ++i) recorders_[i]->flush();
    open(tries);
  }
  /// Keeps the trace of try `chosen` of growth `growth`; throws InputError if a file could not be written.
  void keep(int growth, int chosen) {
    const size_t keptIndex = firstOfGrowth_.at(growth) + chosen;
    for (size_t i = 0; i < files_.size(); ++i) {
      recorders_[i]->flush();
      files_[i]->close();
      if (!*files_[i] && i == keptIndex) throw InputError("--trace: writing " + parts_[i] + " failed (disk full?)");
    }
    if (std::rename(parts_[keptIndex].c_str(), path_.c_str()) != 0)
      throw InputError("--trace: cannot rename " + parts_[keptIndex] + " to " + path_);
    parts_[keptIndex].clear();
    discard();
  }

private:
  void open(int tries) {
    const size_t growth = firstOfGrowth_.size();
    firstOfGrowth_.push_back(parts_.size());
    for (int k = 0; k < tries; ++k) {
      parts_.push_back(path_ + (growth > 0 ? ".growth" + std::to_string(growth) : std::string()) +
                       (tries == 1 ? std::string() : ".try" + std::to_string(k)) + ".part");
      files_.push_back(std::make_unique<std::ofstream>(parts_.back(), std::ios::binary | std::ios::trunc));
      if (!*files_.back()) {
        discard();
        throw InputError("--trace: cannot write " + parts_.back());
      }
      recorders_.push_back(std::make_unique<TraceRecorder>(files_.back().get(), false));
    }
  }
  void discard() {
    for (const std::string& p : parts_)
      if (!p.empty()) std::remove(p.c_str());
    parts_.clear();
  }
  std::string path_;
  std::vector<size_t> firstOfGrowth_;  // index in parts_ of each growth's try 0
  std::vector<std::string> parts_;
  std::vector<std::unique_ptr<std::ofstream>> files_;
  std::vector<std::unique_ptr<TraceRecorder>> recorders_;
};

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
  specs.push_back({"--symmetry", "PLANE",
                   "symmetry mode: an exactly mirror-symmetric model about the plane through PX,PY,PZ with normal "
                   "NX,NY,NZ, or 'auto' to fit it (docs/symmetry.md)"});
  specs.push_back({"--symmetry-plane-type", "T",
                   "Zome plane type aligned with the symmetry plane (default 1; 2 and 3 are refused: their mirror is "
                   "no symmetry of the Zome system)"});
  specs.push_back({"--symmetry-max-residual", "R",
                   "refuse a surface whose symmetry residual (RMS distance of its mirror image / bounding-box "
                   "diagonal) exceeds R (default 0.01)"});
  specs.push_back({"--report", "REPORT", "write the report (figures, parameters, error) as JSON"});
  specs.push_back({"--trace", "TRACE",
                   "write the search trace: one JSON line per segment fill (segment, every candidate, cut groups, "
                   "winner) and per repair, of the try written (larger and slower; docs/engine.md)"});
  specs.push_back({"--set", "K=V,...",
                   "engine parameters by name, e.g. maxNodeDistance=0.5,maxBranching=6 (known: " +
                       parameterNames(ParameterScope::Grow) + "), and the run's without a flag of their own (" +
                       runSettableNames() + "; docs/engine.md)"});
  specs.push_back({"--checkpoint", "FILE",
                   "save the growth state to FILE (atomically) every --checkpoint-interval seconds and when the run "
                   "stops (Ctrl-C, --time-limit, --max-steps, done)"});
  specs.push_back({"--checkpoint-interval", "S", "seconds between two checkpoint saves (default 30)"});
  specs.push_back({"--resume", "FILE",
                   "continue the run that wrote checkpoint FILE (same input and options) to the same model as an "
                   "uninterrupted run; keeps saving to FILE unless --checkpoint names another"});
  specs.push_back({"--quiet", "", "no progress line"});
  return specs;
}

}  // namespace

int runRationalize(int argc, char** argv) {
  const std::string usage =
            "zome rationalize INPUT -o MODEL.zome.json [--faces N | --scale L | --height LEN | --width LEN]\n"
            "                 [--seed-vertex I | --seed X,Y,Z]\n"
            "                 [--symmetry PX,PY,PZ,NX,NY,NZ | --symmetry auto] [--symmetry-plane-type 1|2|3]\n"
            "                 [--alpha A] [--max-depth D] [--tries K] [--threads T] [--time-limit S] [--report REPORT.json]\n"
            "                 [--trace TRACE.jsonl] [--checkpoint FILE [--checkpoint-interval S]] [--resume FILE]\n"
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
  if (auto s = args.value("--set")) applySettings(*s, opt);
  if (auto s = args.value("--symmetry")) {
    opt.symmetry.enabled = true;
    if (*s != "auto") opt.symmetry.plane = parsePlane(*s);
  } else if (args.has("--symmetry-plane-type") || args.has("--symmetry-max-residual")) {
    throw OptionsError("--symmetry-plane-type and --symmetry-max-residual need --symmetry PLANE or --symmetry auto");
  }
  if (auto t = args.integer("--symmetry-plane-type")) {
    if (*t < 1 || *t > 3) throw OptionsError("--symmetry-plane-type must be 1, 2 or 3, got " + *args.value("--symmetry-plane-type"));
    opt.symmetry.planeType = (int)*t;
  }
  if (auto r = args.number("--symmetry-max-residual")) {
    if (!(*r > 0 && *r <= 1))
      throw OptionsError("--symmetry-max-residual must be in (0, 1], got " + *args.value("--symmetry-max-residual"));
    opt.symmetry.maxResidual = *r;
  }
  if (auto c = args.value("--checkpoint")) {
    if (c->empty()) throw OptionsError("--checkpoint expects a file name");
    opt.checkpoint.path = *c;
  }
  if (auto r = args.value("--resume")) {
    if (r->empty()) throw OptionsError("--resume expects a checkpoint file name");
    if (args.has("--trace"))
      throw OptionsError("--trace and --resume exclude each other (a trace records searches, a resume skips them)");
    opt.checkpoint.resumeFrom = *r;
    if (opt.checkpoint.path.empty()) opt.checkpoint.path = *r;
  }
  if (auto s = args.number("--checkpoint-interval")) {
    if (!args.has("--checkpoint") && !args.has("--resume"))
      throw OptionsError("--checkpoint-interval needs --checkpoint FILE or --resume FILE");
    if (!(*s > 0)) throw OptionsError("--checkpoint-interval must be > 0 seconds, got " + *args.value("--checkpoint-interval"));
    opt.checkpoint.intervalSeconds = *s;
  }
  opt.limits.cancel = &gInterrupted;
  opt.validate();

  // The repairs and what they mean for the run (seed vertex, filled holes): libzome's, as the studio's.
  const PrepareOptions repair = repairOptions(args);
  const PreparedInput in = prepareInput(readPolygonSoup(input), repair);
  const PreparedSurface& prepared = in.prepared;
  // The checkpoint names the input file by its bytes (the repairs are covered by the surface's
  // fingerprint, taken by libzome).
  if (!opt.checkpoint.path.empty()) opt.checkpoint.inputIdentity = fileFingerprint(input);
  if (!args.has("--quiet")) printRepairSteps(prepared, std::cout);
  const TriMesh& mesh = prepared.mesh;
  in.adapt(opt, "--seed-vertex");  // a seed vertex of the file on the repaired mesh; the filled holes

  ProgressLine progress(args.has("--quiet"));
  std::unique_ptr<TraceFiles> trace;
  if (auto t = args.value("--trace")) {
    if (t->empty()) throw OptionsError("--trace expects a file name");
    trace = std::make_unique<TraceFiles>(*t, opt.tries);
    opt.tryObserver = [&trace](int k) -> Observer* { return trace->recorder(k); };
  }
  ObserverFan observers({&progress, trace ? trace->recorder(0) : nullptr});
  // A faces correction's further growths: trace files of their own; the progress line says which.
  std::unique_ptr<ObserverFan> laterObservers;
  opt.onFacesCorrection = [&](const RationalizeOptions& growth) -> Observer* {
    progress.nextGrowth();
    if (!trace) return &observers;
    trace->nextGrowth(growth.tries);
    laterObservers = std::make_unique<ObserverFan>(std::vector<Observer*>{&progress, trace->recorder(0)});
    return laterObservers.get();
  };
  gInterrupted.store(false);
  auto previous = std::signal(SIGINT, onInterrupt);
  RationalizeResult r;
  try {
    r = rationalize(mesh, opt, &observers);
  } catch (...) {
    std::signal(SIGINT, previous);
    throw;
  }
  std::signal(SIGINT, previous);
  if (trace) trace->keep(r.facesCorrection ? r.facesCorrection->kept : 0, r.chosenTry);

  if (r.model.panels.empty()) {
    error(std::string("no panel was grown (") + stopReasonName(r.stats.stopReason) + "): nothing written");
    return kFailure;
  }
  // Every grown model must pass the validator; one that does not is an engine bug.
  const CheckReport check = checkModel(r.model);
  r.report["check"] = check.toJson();
  in.addToReport(r.report);
  if (r.report.contains("holes") && !args.has("--quiet"))
    for (const auto& h : r.report["holes"]["holes"])
      if (h["larger_than_a_panel"].get<bool>())
        std::cout << "input: hole " << in.holeIndex[h["hole"].get<size_t>()] + 1 << " (area " << h["area"].get<double>()
                  << ") is larger than a panel (b0^2): " << h["what"].get<std::string>() << "\n";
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
                "%ld faces (%d triangles, %d quads, quad:tri %.2f), %d fixes, %d hole nodes, coverage %.1f%%, "
                "sheets %.2f, mean distance %.3f b0, %.1f s%s\n",
                rep["faces"].get<long>(), rep["triangles"].get<int>(), rep["quads"].get<int>(),
                rep["quadToTri"].get<double>(), rep["fixes"].get<int>(), r.stats.openHoles, 100.0 * r.metrics.coverage,
                r.metrics.sheets,
                r.metrics.meanDistance, rep["seconds"].get<double>(),
                r.stats.stopReason == StopReason::Done ? "" : (std::string(" (stopped: ") + stopReasonName(r.stats.stopReason) + ")").c_str());
  std::cout << line;
  if (const auto& c = r.facesCorrection) std::cout << "faces: " << c->summary() << "\n";
  if (opt.grow.improveRounds > 0) {
    const GrowStats::Improvement& im = r.stats.improvement;
    std::snprintf(line, sizeof line,
                  "local improvement: %d of %d attempts kept; holes %d -> %d, panel cost %.3f -> %.3f, "
                  "largest sample distance %.3f -> %.3f b0, %.1f s\n",
                  im.kept, im.attempts, im.holesBefore, im.holesAfter, im.costBefore, im.costAfter,
                  im.maxDistanceBefore, im.maxDistanceAfter, im.seconds);
    std::cout << line;
  }
  if (rep.contains("symmetry")) {
    const auto& s = rep["symmetry"];
    const auto& n = s["plane"]["normal"];
    const auto& p = s["plane"]["point"];
    std::snprintf(line, sizeof line,
                  "symmetry: %s plane through (%.4g, %.4g, %.4g), normal (%.4f, %.4f, %.4f), Zome plane type %d, "
                  "residual %.3g %% of the diagonal; chain %d nodes, distance to the section %.3f b0 mean, %.3f max; "
                  "mirror-symmetric: %s\n",
                  s["fitted"].get<bool>() ? "fitted" : "given", p[0].get<double>(), p[1].get<double>(),
                  p[2].get<double>(), n[0].get<double>(), n[1].get<double>(), n[2].get<double>(),
                  s["planeType"].get<int>(), 100.0 * s["residual"].get<double>(), s["chainNodes"].get<int>(),
                  s["chainDistanceMean"].get<double>(), s["chainDistanceMax"].get<double>(),
                  s["exactlySymmetric"].get<bool>() ? "exactly" : "NO");
    std::cout << line;
  }
  const io::PhysicalSize size = io::physicalSize(r.model);
  std::cout << "real size: " << io::formatMillimetres(size.widthMm()) << " wide x "
            << io::formatMillimetres(size.heightMm()) << " high x " << io::formatMillimetres(size.depthMm())
            << " deep (ball centres; b0 = " << io::formatMillimetres(size.b0Mm) << ")\n";
  // A partial model is valid but unfinished: a batch script must be able to tell it from a finished
  // one. So is a faces correction whose last growth was stopped (a resume would grow it on).
  const bool cut = r.facesCorrection && r.facesCorrection->stopped();
  return r.stats.stopReason == StopReason::Done && !cut ? kOk : kStopped;
}

}  // namespace zome::cli
