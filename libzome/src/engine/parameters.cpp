#include "zome/parameters.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

#include "zome/error.hpp"
#include "zome/rationalize.hpp"

namespace zome {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string number(double v) {
  std::ostringstream s;
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15) s << (long long)v;  // 10000000, not 1e+07
  else s << v;
  return s.str();
}

// Stores a checked value in a member of any numeric type (the check already ran).
template <class T>
void store(T& member, double v) {
  if constexpr (std::is_same_v<T, bool>) member = v != 0;
  else member = static_cast<T>(v);
}

// Largest magnitude an integer member may take (values are checked against it before storing).
template <class T>
constexpr double integerLimit() {
  if constexpr (std::is_same_v<T, int>) return 2e9;
  else return 1e15;
}

}  // namespace

// One line per parameter: the member, then its kind, range, unit, help and CLI flag.
#define ZOME_GROW(member)                                                                       \
  #member, [](const GrowOptions& o) { return (double)o.member; },                               \
      [](GrowOptions& o, double v) { store(o.member, v); },                                     \
      [](const GrowOptions& o) { return nlohmann::json(o.member); }, nullptr, nullptr, nullptr, \
      integerLimit<std::decay_t<decltype(GrowOptions{}.member)>>()
#define ZOME_RUN(member, path)                                                                     \
  #member, nullptr, nullptr, nullptr, [](const RationalizeOptions& o) { return (double)o.path; }, \
      [](RationalizeOptions& o, double v) { store(o.path, v); },                                   \
      [](const RationalizeOptions& o) { return nlohmann::json(o.path); },                          \
      integerLimit<std::decay_t<decltype(RationalizeOptions{}.path)>>()

namespace {

using K = ParameterKind;

// The rows, in a form that is easy to read and write; parameters() turns them into Parameters.
struct Row {
  const char* name;
  double (*getGrow)(const GrowOptions&);
  void (*setGrow)(GrowOptions&, double);
  nlohmann::json (*jsonGrow)(const GrowOptions&);
  double (*getRun)(const RationalizeOptions&);
  void (*setRun)(RationalizeOptions&, double);
  nlohmann::json (*jsonRun)(const RationalizeOptions&);
  double integerLimit;
  ParameterKind kind;
  double min, max;
  bool minExclusive;
  const char* zeroMeans;
  const char* unit;
  const char* help;
  const char* cliFlag;
  bool inJson;
};

const Row kRows[] = {
    // --- engine (GrowOptions) ---
    {ZOME_GROW(alpha), K::Double, 0, 1, false, nullptr, "",
     "weight of orientation vs closeness energy in the panel cost (the paper's 2/3 is 0.667)", "--alpha", true},
    {ZOME_GROW(costSamples), K::Int, 1, 16, false, nullptr, "steps per edge",
     "cost sample density: regular grid steps per panel edge", nullptr, true},
    {ZOME_GROW(maxDepth), K::Int, 1, 8, false, nullptr, "panels", "maximal panels per segment fill (OptFill depth)",
     "--max-depth", true},
    {ZOME_GROW(maxBranching), K::Int, 1, kInf, false, nullptr, "panels",
     "safety net: valid candidate panels recursed into per level of a fill (the search is exact below it)", nullptr, true},
    {ZOME_GROW(fillBudget), K::Int, 100, kInf, false, nullptr, "candidates",
     "safety net: candidate panels examined per fill before the best fill found is taken", nullptr, true},
    {ZOME_GROW(firstFillBudget), K::Int, 100, kInf, false, nullptr, "candidates",
     "safety net: candidate panels examined per fill before a search that has found no fill gives up", nullptr, true},
    {ZOME_GROW(maxTiltDeg), K::Double, 0, 180, true, nullptr, "degrees",
     "largest tilt of a panel's normal against the surface normal at the active node", nullptr, true},
    {ZOME_GROW(maxTiltInteriorDeg), K::Double, 0, 180, true, nullptr, "degrees",
     "the same bound at an active node farther than 2 b0 from the rim (where a failed fill is a deadlock)", nullptr,
     true},
    {ZOME_GROW(maxNodeDistance), K::Double, 0, kInf, true, nullptr, "b0",
     "boundary rule: largest distance of a new node to the surface", nullptr, true},
    {ZOME_GROW(maxPanelDistance), K::Double, 0, kInf, true, nullptr, "b0",
     "boundary rule: largest distance of a panel's cost samples to the surface", nullptr, true},
    {ZOME_GROW(maxPanelGridDistance), K::Double, 0, kInf, true, nullptr, "b0",
     "boundary rule: largest distance of a point of a panel's 4-per-edge grid to the surface", nullptr, true},
    {ZOME_GROW(rimOverhang), K::Double, 0, kInf, false, nullptr, "b0",
     "boundary rule: how far the model may overhang the rim of the surface", nullptr, true},
    {ZOME_GROW(overlapMargin), K::Double, 0, 1, false, nullptr, "b0",
     "one-sheet rule: how deep a new panel may lap over or under a neighbouring panel (seen along the surface "
     "normal)",
     nullptr, true},
    {ZOME_GROW(maxRepairs), K::Int, 0, kInf, false, nullptr, "repairs", "deadlock repairs allowed in one run", nullptr,
     true},
    {ZOME_GROW(maxRepairLevel), K::Int, 1, kInf, false, nullptr, "x longest strut",
     "largest deletion radius multiplier at one place", nullptr, true},
    {ZOME_GROW(maxAttemptsPerNode), K::Int, 1, kInf, false, nullptr, "attempts",
     "times a front node may fail before it is finished for good", nullptr, true},
    {ZOME_GROW(improveRounds), K::Int, 0, 16, false, "off", "rounds",
     "local improvement after the growth: rounds over the worst places, each re-filled and kept only where the "
     "model gets better",
     "--improve", true},
    {ZOME_GROW(improveLevels), K::Int, 1, 4, false, nullptr, "x longest strut",
     "local improvement: deletion radii tried at one place (1x, 2x, ... the longest strut there)", nullptr, true},
    {ZOME_GROW(mergeTriangles), K::Bool, 0, 1, false, nullptr, "",
     "when the growth is done, two triangles that share a strut and form a quad of the panel set become that quad "
     "(where it passes the panel rules and costs no more)",
     nullptr, true},
    {ZOME_GROW(maxPanels), K::Int, 1, kInf, false, nullptr, "panels", "safety bound on the model size", nullptr, true},
    {ZOME_GROW(threads), K::Int, 1, 1024, false, "all cores", "",
     "threads for candidate evaluation (the result does not depend on it)", "--threads", false},
    {ZOME_GROW(progressInterval), K::Double, 0, kInf, false, nullptr, "seconds",
     "minimal time between progress events", nullptr, false},
    // --- run (RationalizeOptions) ---
    {ZOME_RUN(faces, faces), K::Int, 1, 1e7, false, "not given: 500 panels unless another size is given", "panels",
     "approximate number of panels (chooses b0)", "--faces", true},
    {ZOME_RUN(scale, scale), K::Double, 0, kInf, true, "not given: derived from faces", "world units",
     "world length of a b0 strut (instead of faces)", "--scale", true},
    {ZOME_RUN(heightMetres, heightMetres), K::Double, 0, kInf, true, "not given", "m",
     "real height of the built model (the surface's world Y extent) sets b0", "--height", false},
    {ZOME_RUN(widthMetres, widthMetres), K::Double, 0, kInf, true, "not given", "m",
     "real width of the built model (the surface's world X extent) sets b0", "--width", false},
    {ZOME_RUN(facesScale, facesScale), K::Double, 0, kInf, true, nullptr, "",
     "panel count law: faces = facesScale * (sqrt(area) / b0)^facesExponent", nullptr, true},
    {ZOME_RUN(facesExponent, facesExponent), K::Double, 1, 4, false, nullptr, "", "panel count law exponent", nullptr,
     true},
    {ZOME_RUN(facesSmoothness, facesSmoothness), K::Double, 0, 1, false, "off", "",
     "panel count law on a smooth surface (M = total mean curvature / sqrt(area) < 8, mean curvature x b0 < 0.2): "
     "count x (1 - facesSmoothness * ln(8 / M))",
     nullptr, true},
    {ZOME_RUN(facesCalibration, facesCalibration), K::Double, 0, 0.5, false, nullptr, "",
     "with --faces: share of the panels grown first to correct b0 for the surface (0 = the count law alone)",
     "--faces-calibration", false},
    {ZOME_RUN(facesTolerance, facesTolerance), K::Double, 0, 1, false, "off", "share",
     "with --faces: when the model's count misses it by more than this share, grow again at a corrected b0 "
     "(at most 3 growths) and keep the closest count",
     "--faces-tolerance", true},
    {ZOME_RUN(tries, tries), K::Int, 1, 16, false, nullptr, "",
     "growths under different node orientations, in parallel; the best is kept", "--tries", true},
    {ZOME_RUN(orientation, orientation), K::Int, 0, 1000, false, nullptr, "",
     "node orientation of the first try (try k grows under orientation N + k; 0: the input's axes)", "--orientation", true},
    {ZOME_RUN(timeLimitSeconds, limits.timeLimitSeconds), K::Double, 0, kInf, true, "no limit", "seconds",
     "stop growing after this time and keep the partial model", "--time-limit", true},
    {ZOME_RUN(maxSteps, limits.maxSteps), K::Int, 1, kInf, false, "no limit", "steps",
     "stop after this many segment fills attempted (a deterministic stop, e.g. to test --resume)", "--max-steps",
     false},
    {ZOME_RUN(allowRemesh, allowRemesh), K::Bool, 0, 1, false, nullptr, "",
     "remesh a working copy where the input is coarse or irregular", nullptr, false},
};

#undef ZOME_GROW
#undef ZOME_RUN

}  // namespace

const std::vector<Parameter>& parameters() {
  static const std::vector<Parameter> table = [] {
    std::vector<Parameter> t;
    for (const Row& r : kRows) {
      Parameter p{r.name,    r.kind,      r.getGrow ? ParameterScope::Grow : ParameterScope::Run,
                  r.min,     r.max,       r.minExclusive,
                  r.zeroMeans, r.unit,    r.help,
                  r.cliFlag, r.inJson,    r.getGrow,
                  r.setGrow, r.jsonGrow,  r.getRun,
                  r.setRun,  r.jsonRun};
      // An integer member cannot hold more than its type: the range says so.
      if (r.kind == K::Int && p.max > r.integerLimit) p.max = r.integerLimit;
      t.push_back(p);
    }
    return t;
  }();
  return table;
}

const Parameter* findParameter(const std::string& name) {
  for (const Parameter& p : parameters())
    if (name == p.name) return &p;
  return nullptr;
}

std::string parameterNames(ParameterScope scope) {
  std::string names;
  for (const Parameter& p : parameters())
    if (p.scope == scope) names += (names.empty() ? "" : ", ") + std::string(p.name);
  return names;
}

const Parameter& parameter(const std::string& name) {
  if (const Parameter* p = findParameter(name)) return *p;
  throw OptionsError("unknown engine parameter '" + name + "' (known: " + parameterNames(ParameterScope::Grow) + ", " +
                     parameterNames(ParameterScope::Run) + ")");
}

double Parameter::defaultValue() const {
  if (scope == ParameterScope::Grow) return getGrow_(GrowOptions{});
  return getRun_(RationalizeOptions{});
}

bool Parameter::accepts(double v, bool allowZero) const {
  if (!std::isfinite(v)) return false;
  if (allowZero && zeroMeans && v == 0) return true;
  if (kind != ParameterKind::Double && v != std::floor(v)) return false;
  if (kind == ParameterKind::Bool) return v == 0 || v == 1;
  return (minExclusive ? v > min : v >= min) && v <= max;
}

std::string Parameter::rangeText() const {
  if (kind == ParameterKind::Bool) return "0 or 1";
  std::string r;
  if (std::isinf(max)) r = (minExclusive ? "> " : ">= ") + number(min);
  else if (minExclusive) r = "(" + number(min) + ", " + number(max) + "]";
  else r = number(min) + ".." + number(max);
  if (kind == ParameterKind::Int) r += ", an integer";
  if (zeroMeans) r += std::string("; 0 = ") + zeroMeans;
  return r;
}

void Parameter::check(double v, const std::string& label, bool allowZero) const {
  const std::string who = label.empty() ? std::string(name) : label;
  if (accepts(v, allowZero)) return;
  if (kind != ParameterKind::Double && std::isfinite(v) && v != std::floor(v) && std::fabs(v) <= max)
    throw OptionsError(who + " must be an integer, got " + number(v));
  std::string range = rangeText();
  if (!allowZero && zeroMeans) range = range.substr(0, range.find("; 0 = "));
  throw OptionsError(who + " = " + number(v) + " is out of range (" + range + ")");
}

double Parameter::get(const RationalizeOptions& o) const {
  return scope == ParameterScope::Grow ? getGrow_(o.grow) : getRun_(o);
}

void Parameter::set(RationalizeOptions& o, double v) const {
  check(v);
  if (scope == ParameterScope::Grow) setGrow_(o.grow, v);
  else setRun_(o, v);
}

double Parameter::get(const GrowOptions& o) const {
  if (scope != ParameterScope::Grow) throw OptionsError(std::string(name) + " is not an engine (GrowOptions) parameter");
  return getGrow_(o);
}

void Parameter::set(GrowOptions& o, double v) const {
  if (scope != ParameterScope::Grow) throw OptionsError(std::string(name) + " is not an engine (GrowOptions) parameter");
  check(v);
  setGrow_(o, v);
}

nlohmann::json Parameter::json(const RationalizeOptions& o) const {
  return scope == ParameterScope::Grow ? jsonGrow_(o.grow) : jsonRun_(o);
}

nlohmann::json Parameter::json(const GrowOptions& o) const {
  if (scope != ParameterScope::Grow) throw OptionsError(std::string(name) + " is not an engine (GrowOptions) parameter");
  return jsonGrow_(o);
}

std::string Parameter::describe() const {
  std::string d = help;
  d += " (" + rangeText();
  if (*unit) d += std::string(", in ") + unit;
  const double def = defaultValue();
  if (kind == ParameterKind::Bool) d += std::string("; default ") + (def != 0 ? "1 (on)" : "0 (off)");
  else d += "; default " + number(def);
  return d + ")";
}

void setParameter(RationalizeOptions& o, const std::string& name, double value) { parameter(name).set(o, value); }

std::vector<std::pair<std::string, double>> parseSettings(const std::string& list) {
  std::vector<std::pair<std::string, double>> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      throw OptionsError("--set expects NAME=VALUE items separated by commas, got '" + item + "'");
    const std::string name = item.substr(0, eq), text = item.substr(eq + 1);
    double value = 0;
    size_t used = 0;
    try {
      value = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size() || !std::isfinite(value))
      throw OptionsError("--set " + name + " expects a finite number, got '" + text + "'");
    out.emplace_back(name, value);
  }
  return out;
}

double getParameter(const RationalizeOptions& o, const std::string& name) { return parameter(name).get(o); }

}  // namespace zome
