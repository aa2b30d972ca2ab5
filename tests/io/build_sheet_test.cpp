#include <algorithm>
#include <filesystem>
#include <set>

#include <unistd.h>

#include <gtest/gtest.h>

#include "io/export_fixtures.hpp"
#include "io/xml_scan.hpp"
#include "zome/error.hpp"
#include "zome/io/atomic_file.hpp"
#include "zome/io/build_sheet.hpp"
#include "zome/io/render.hpp"

using namespace zome;
using namespace zome::io;

namespace {

size_t countOf(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Every strut exactly once; every strut after the first touches a ball already placed; ball
// numbers are 1..N in order of first use; steps hold at most strutsPerStep struts.
void expectBuildable(const ZomeModel& m, const AssemblyPlan& plan, int perStep) {
  std::vector<int> seen(plan.struts.size(), 0);
  std::vector<char> placed(m.nodes.size(), 0);
  int nextNumber = 1;
  bool first = true;
  std::set<int> closed;
  for (const AssemblyStep& st : plan.steps) {
    EXPECT_GE((int)st.struts.size(), 1);
    EXPECT_LE((int)st.struts.size(), perStep);
    for (int s : st.struts) {
      ++seen[s];
      const ModelStrut& ms = plan.struts[s];
      if (!first) {
        EXPECT_TRUE(placed[ms.from] || placed[ms.to]) << "strut " << s << " floats free";
      }
      first = false;
      for (int node : {ms.from, ms.to})
        if (!placed[node]) {
          placed[node] = 1;
          EXPECT_EQ(plan.ballNumber[node], nextNumber++);
        }
    }
    for (int p : st.completedPanels) EXPECT_TRUE(closed.insert(p).second);
  }
  for (int n : seen) EXPECT_EQ(n, 1);
  EXPECT_EQ(nextNumber - 1, (int)m.nodes.size());
  EXPECT_EQ(closed.size(), m.panels.size());
}

}  // namespace

TEST(BuildSheet, PlanByDistanceFromPanelZero) {
  const ZomeModel m = fixture::gridModel(4, 3);
  const AssemblyPlan plan = planAssembly(m, 5);
  EXPECT_EQ(plan.order, "distance from panel 0");
  expectBuildable(m, plan, 5);
  // Panel 0's balls come first.
  for (int v : m.panels[0]) EXPECT_LE(plan.ballNumber[v], 4);
}

TEST(BuildSheet, PlanFollowsNodeArrivalWhenPresent) {
  ZomeModel m = fixture::gridModel(3, 3);
  // Grow from the far corner: arrival = distance from node 15 (i = 3, j = 3).
  nlohmann::json arrival = nlohmann::json::array();
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= 3; ++i) arrival.push_back((3 - i) + (3 - j));
  m.extra["node_arrival"] = arrival;
  const AssemblyPlan plan = planAssembly(m, 4);
  EXPECT_EQ(plan.order, "node_arrival");
  expectBuildable(m, plan, 4);
  EXPECT_LE(plan.ballNumber[15], 4);  // the far corner's panel is built first
  m.extra["node_arrival"] = "not a list";
  EXPECT_EQ(planAssembly(m, 4).order, "distance from panel 0");
  EXPECT_THROW(planAssembly(m, 0), OptionsError);
}

TEST(BuildSheet, HtmlHasPicturePartsAndSteps) {
  const ZomeModel m = fixture::twoPanelModel(true);
  BuildSheetOptions o;
  o.strutsPerStep = 3;
  o.title = "two <panels>";
  const std::string doc = buildSheetHtml(m, o);
  const AssemblyPlan plan = planAssembly(m, 3);
  EXPECT_EQ(doc.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(doc.find("two &lt;panels&gt;"), std::string::npos);
  EXPECT_EQ(countOf(doc, "<svg "), 1 + plan.steps.size());  // overview + one close-up per step
  for (size_t k = 1; k <= plan.steps.size(); ++k) EXPECT_NE(doc.find("<h3>Step " + std::to_string(k) + "</h3>"), std::string::npos);
  EXPECT_NE(doc.find("PZB-BAL-W"), std::string::npos);
  EXPECT_NE(doc.find("PST-B0-BLU"), std::string::npos);
  EXPECT_EQ(countOf(doc, "<li>"), plan.struts.size());
  EXPECT_EQ(doc.find("<script"), std::string::npos);
  EXPECT_EQ(doc.find("http://www.w3.org/2000/svg\" viewBox") != std::string::npos, true);
  o.maxStepPictures = 0;
  EXPECT_EQ(countOf(buildSheetHtml(m, o), "<svg "), 1u);
  o.strutsPerStep = 99;
  EXPECT_THROW(buildSheetHtml(m, o), OptionsError);
}

TEST(BuildSheet, WrittenAtomicallyAndRefusesInvalid) {
  const auto dir = std::filesystem::temp_directory_path() / ("zome_sheet_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ZomeModel bad = fixture::gridModel(2, 2);
  bad.nodes[4].z = Golden{1, 0};
  EXPECT_THROW(writeBuildSheet(bad, (dir / "b.html").string()), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  writeBuildSheet(fixture::gridModel(2, 2), (dir / "b.html").string());
  EXPECT_GT(std::filesystem::file_size(dir / "b.html"), 1000u);
  std::filesystem::remove_all(dir);
}

TEST(Render, SvgIsWellFormedAndPaintsFarToNear) {
  ZomeModel m = fixture::gridModel(2, 1);
  const std::string svg = renderModelSvg(m);
  const auto root = fixture::parseXml(svg);
  EXPECT_EQ(root.name, "svg");
  size_t polygons = 0, lines = 0, circles = 0;
  for (const auto& c : root.children) {
    polygons += c.name == "polygon";
    lines += c.name == "line";
    circles += c.name == "circle";
  }
  EXPECT_EQ(polygons, m.panels.size());
  EXPECT_EQ(lines, modelStruts(m).size());
  EXPECT_EQ(circles, m.nodes.size());
  // Painter's algorithm: a nearer polygon is drawn after a farther one.
  Scene scene;
  View v;
  v.width = v.height = 100;
  v.pixelsPerUnit = 10;
  scene.polygons.push_back({{{-1, -1, 1}, {1, -1, 1}, {0, 1, 1}}, Rgb{255, 0, 0}, 1.0, false});   // near
  scene.polygons.push_back({{{-1, -1, -1}, {1, -1, -1}, {0, 1, -1}}, Rgb{0, 0, 255}, 1.0, false});  // far
  const std::string two = renderSvg(scene, v);
  EXPECT_LT(two.find("#0000ff"), two.find("#ff0000"));
  RenderOptions bad;
  bad.width = 1;
  EXPECT_THROW(renderModelSvg(m, bad), OptionsError);
}
