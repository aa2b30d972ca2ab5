// The parameter table (parameters.hpp) is the one source of names, ranges and defaults: these tests
// hold GrowOptions::set / validate / toJson, RationalizeOptions::validate and the cost defaults to it.
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "zome/cost.hpp"
#include "zome/error.hpp"
#include "zome/grow_options.hpp"
#include "zome/parameters.hpp"
#include "zome/rationalize.hpp"

using namespace zome;

namespace {

// A value just outside the parameter's range (below it when the range has no upper end).
double outside(const Parameter& p) {
  if (p.kind == ParameterKind::Bool) return 2;
  if (std::isfinite(p.max)) return p.max + 1;
  if (p.zeroMeans) return p.min - 1;  // 0 itself means "not given"
  return p.minExclusive ? p.min : p.min - 1;
}

// A value inside the range other than the default (for round trips).
double inside(const Parameter& p) {
  if (p.kind == ParameterKind::Bool) return p.defaultValue() != 0 ? 0 : 1;
  const double lo = p.minExclusive ? p.min + 1 : p.min;
  double v = std::isfinite(p.max) ? (p.kind == ParameterKind::Int ? std::floor((lo + p.max) / 2) : (lo + p.max) / 2)
                                  : lo + 3;
  if (v == p.defaultValue()) v = p.kind == ParameterKind::Int ? v + 1 : v * 0.5 + lo * 0.5;
  return v;
}

}  // namespace

TEST(Parameters, NamesAreUniqueAndDescribed) {
  std::set<std::string> names;
  for (const Parameter& p : parameters()) {
    EXPECT_TRUE(names.insert(p.name).second) << p.name;
    EXPECT_GT(std::string(p.help).size(), 10u) << p.name;
    EXPECT_LE(p.min, p.max) << p.name;
    EXPECT_EQ(findParameter(p.name), &p);
    // describe() (the CLI's help line, the toolbox's tooltip) names the default and the range.
    EXPECT_NE(p.describe().find("default"), std::string::npos) << p.name;
    EXPECT_NE(p.describe().find(p.rangeText()), std::string::npos) << p.name;
  }
  EXPECT_EQ(findParameter("nosuch"), nullptr);
  EXPECT_THROW(parameter("nosuch"), OptionsError);
  // Every GrowOptions number the old set() knew is in the table, with the run-level ones.
  for (const char* n : {"alpha", "costSamples", "maxDepth", "maxBranching", "fillBudget", "firstFillBudget", "maxTiltDeg", "maxNodeDistance",
                        "rimOverhang", "maxRepairs", "maxRepairLevel", "maxAttemptsPerNode", "maxPanels", "threads",
                        "faces", "scale", "heightMetres", "widthMetres", "tries", "timeLimitSeconds"})
    EXPECT_NE(findParameter(n), nullptr) << n;
}

TEST(Parameters, DefaultsAreTheStructsAndLieInTheirRange) {
  const GrowOptions g;
  const RationalizeOptions r;
  for (const Parameter& p : parameters()) {
    EXPECT_EQ(p.defaultValue(), p.get(r)) << p.name;
    if (p.scope == ParameterScope::Grow) {
      EXPECT_EQ(p.defaultValue(), p.get(g)) << p.name;
    }
    EXPECT_TRUE(p.accepts(p.defaultValue())) << p.name << " default " << p.defaultValue() << " not in " << p.rangeText();
  }
  // One default per parameter: the cost function's defaults are the engine's.
  EXPECT_EQ(CostOptions{}.alpha, g.alpha);
  EXPECT_EQ(CostOptions{}.samplesPerEdge, g.costSamples);
  EXPECT_EQ(parameter("alpha").defaultValue(), 0.3);
  // `zome rationalize` grows two tries by default, and so does the library.
  EXPECT_EQ(parameter("tries").defaultValue(), 2);
}

TEST(Parameters, SetGetAndRangesAgreeWithValidate) {
  for (const Parameter& p : parameters()) {
    RationalizeOptions o;
    const double v = inside(p);
    ASSERT_TRUE(p.accepts(v)) << p.name << " " << v;
    p.set(o, v);
    EXPECT_EQ(p.get(o), v) << p.name;
    EXPECT_EQ(getParameter(o, p.name), v) << p.name;
    // Out of range: set() refuses and leaves the value; written directly, validate() refuses.
    const double bad = outside(p);
    EXPECT_THROW(p.set(o, bad), OptionsError) << p.name << " " << bad;
    EXPECT_EQ(p.get(o), v) << p.name;
    if (p.kind == ParameterKind::Bool) continue;  // a bool member cannot hold a bad value
    RationalizeOptions direct;
    if (p.scope == ParameterScope::Grow) p.setGrow_(direct.grow, bad);
    else p.setRun_(direct, bad);
    EXPECT_THROW(direct.validate(), OptionsError) << p.name << " " << bad;
    try {
      direct.validate();
    } catch (const OptionsError& e) {
      EXPECT_NE(std::string(e.what()).find(p.name), std::string::npos) << e.what();
    }
    EXPECT_THROW(p.set(o, std::numeric_limits<double>::quiet_NaN()), OptionsError) << p.name;
    if (p.kind == ParameterKind::Int) {
      EXPECT_THROW(p.set(o, v + 0.5), OptionsError) << p.name;
    }
  }
}

TEST(Parameters, GrowOptionsSetAndJsonReadTheTable) {
  std::vector<std::string> grow;
  for (const Parameter& p : parameters())
    if (p.scope == ParameterScope::Grow) grow.push_back(p.name);
  EXPECT_EQ(GrowOptions::settableNames(), grow);
  GrowOptions g;
  g.set("maxNodeDistance", 0.4);
  EXPECT_EQ(g.maxNodeDistance, 0.4);
  EXPECT_THROW(g.set("maxDepth", 9), OptionsError);  // the range is checked when set
  EXPECT_THROW(g.set("tries", 3), OptionsError);     // a run-level parameter is not a GrowOptions one
  RationalizeOptions r;
  setParameter(r, "tries", 3);
  setParameter(r, "maxDepth", 4);
  EXPECT_EQ(r.tries, 3);
  EXPECT_EQ(r.grow.maxDepth, 4);
  // toJson: b0World, start and the table's grow parameters that change the model, in their C++ types.
  g.b0World = 1;
  const nlohmann::json j = g.toJson();
  std::set<std::string> keys{"b0World", "start"};
  for (const Parameter& p : parameters())
    if (p.scope == ParameterScope::Grow && p.inJson) keys.insert(p.name);
  std::set<std::string> got;
  for (auto it = j.begin(); it != j.end(); ++it) got.insert(it.key());
  EXPECT_EQ(got, keys);
  EXPECT_TRUE(j["maxDepth"].is_number_integer());
  EXPECT_TRUE(j["alpha"].is_number_float());
  EXPECT_FALSE(j.contains("threads"));  // never changes the model
}

TEST(Parameters, ZeroMeansNotGivenOnlyWhereTheTableSaysSo) {
  const Parameter& faces = parameter("faces");
  EXPECT_TRUE(faces.accepts(0));
  EXPECT_FALSE(faces.accepts(0, /*allowZero=*/false));  // `--faces 0` is an error, not "not given"
  EXPECT_THROW(faces.check(0, "--faces", false), OptionsError);
  EXPECT_FALSE(parameter("maxDepth").accepts(0));
  EXPECT_TRUE(parameter("timeLimitSeconds").accepts(0));
  EXPECT_FALSE(parameter("timeLimitSeconds").accepts(-1));
  // The CLI's dedicated flags are the table's.
  std::set<std::string> flags;
  for (const Parameter& p : parameters())
    if (p.cliFlag) flags.insert(p.cliFlag);
  for (const char* f : {"--faces", "--scale", "--height", "--width", "--alpha", "--max-depth", "--tries", "--threads",
                        "--time-limit"})
    EXPECT_EQ(flags.count(f), 1u) << f;
}

TEST(Parameters, SizesExcludeEachOther) {
  RationalizeOptions o;
  o.faces = 100;
  o.heightMetres = 1.2;
  EXPECT_THROW(o.validate(), OptionsError);
  o.faces = 0;
  EXPECT_NO_THROW(o.validate());
  o.widthMetres = 1;
  EXPECT_THROW(o.validate(), OptionsError);
}

TEST(Parameters, SettingsListsAreParsedInOrderAndRefusedWithTheItem) {
  const auto s = parseSettings("alpha=0.5,maxDepth=4, maxTiltDeg=60");
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0], (std::pair<std::string, double>{"alpha", 0.5}));
  EXPECT_EQ(s[1], (std::pair<std::string, double>{"maxDepth", 4.0}));
  EXPECT_EQ(s[2], (std::pair<std::string, double>{" maxTiltDeg", 60.0}));  // names are not looked up here
  EXPECT_TRUE(parseSettings("").empty());
  auto message = [](const std::string& list) {
    try {
      parseSettings(list);
    } catch (const OptionsError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("alpha"), "--set expects NAME=VALUE items separated by commas, got 'alpha'");
  EXPECT_EQ(message("=1"), "--set expects NAME=VALUE items separated by commas, got '=1'");
  EXPECT_EQ(message("alpha="), "--set expects NAME=VALUE items separated by commas, got 'alpha='");
  EXPECT_EQ(message("alpha=0.5x"), "--set alpha expects a finite number, got '0.5x'");
  EXPECT_EQ(message("alpha=inf"), "--set alpha expects a finite number, got 'inf'");
  EXPECT_EQ(message("alpha=abc"), "--set alpha expects a finite number, got 'abc'");
}
