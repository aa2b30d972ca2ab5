#include <filesystem>
#include <map>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "io/export_fixtures.hpp"
#include "zome/error.hpp"
#include "zome/io/atomic_file.hpp"
#include "zome/io/bom.hpp"
#include "zome/io/physical.hpp"

using namespace zome;
using namespace zome::io;

namespace {

std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream l(line);
    while (std::getline(l, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace

TEST(Bom, PartCodesAreVZomes) {
  EXPECT_EQ(ballPartCode(), "PZB-BAL-W");
  EXPECT_EQ(strutPartCode({Color::Blue, 0}), "PST-B0-BLU");
  EXPECT_EQ(strutPartCode({Color::Yellow, 2}), "PST-Y2-YEL");
  EXPECT_EQ(strutPartCode({Color::Red, 1}), "PST-R1-RED");
}

TEST(Bom, TotalsEqualTheModelsCounts) {
  const ZomeModel m = fixture::gridModel(3, 2);
  const PartsList p = partsList(m);
  EXPECT_EQ(p.balls, 12);
  EXPECT_EQ(p.strutTotal, 3 * 3 + 4 * 2);
  EXPECT_EQ(p.struts[(StrutKind{Color::Blue, 0}).index()], 17);
  EXPECT_EQ(p.quads, 6);
  EXPECT_EQ(p.triangles, 0);
  ASSERT_EQ(p.panels.size(), 1u);
  EXPECT_EQ(p.panels[0].count, 6);
  EXPECT_EQ(p.panels[0].edges, "B0 B0 B0 B0");
  EXPECT_EQ(p.panels[0].name[0], 'Q');
  EXPECT_NEAR(p.size.widthMm(), 3 * b0Millimetres(), 1e-9);

  const ZomeModel tq = fixture::twoPanelModel(true);
  const PartsList q = partsList(tq);
  EXPECT_EQ(q.balls, (int)tq.nodes.size());
  EXPECT_EQ(q.strutTotal, (int)modelStruts(tq).size());
  EXPECT_EQ(q.strutTotal, 3 + 4 - 1);
  int sum = 0;
  for (int n : q.struts) sum += n;
  EXPECT_EQ(sum, q.strutTotal);
  int panels = 0;
  for (const PanelCount& c : q.panels) panels += c.count;
  EXPECT_EQ(panels, (int)tq.panels.size());
  EXPECT_EQ(q.triangles, 1);
  EXPECT_EQ(q.quads, 1);
}

TEST(Bom, CsvRowsAndTotals) {
  const ZomeModel m = fixture::twoPanelModel(false);
  const PartsList p = partsList(m);
  const auto rows = csvRows(partsListCsv(p));
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], (std::vector<std::string>{"section", "part", "code", "description", "count", "length_mm"}));
  std::map<std::string, int> totals;
  int strutRows = 0, strutSum = 0, panelSum = 0;
  for (const auto& r : rows) {
    ASSERT_EQ(r.size(), 6u) << r[0];
    if (r[0] == "total") totals[r[1]] = std::stoi(r[4]);
    if (r[0] == "strut") {
      ++strutRows;
      strutSum += std::stoi(r[4]);
      EXPECT_EQ(r[2].substr(0, 4), "PST-");
      EXPECT_GT(std::stod(r[5]), 40.0);
    }
    if (r[0] == "panel") panelSum += std::stoi(r[4]);
    if (r[0] == "ball") {
      EXPECT_EQ(r[2], "PZB-BAL-W");
    }
  }
  EXPECT_EQ(strutRows, 9);
  EXPECT_EQ(totals["balls"], (int)m.nodes.size());
  EXPECT_EQ(totals["struts"], (int)modelStruts(m).size());
  EXPECT_EQ(totals["struts"], strutSum);
  EXPECT_EQ(totals["panels"], (int)m.panels.size());
  EXPECT_EQ(totals["panels"], panelSum);
  EXPECT_EQ(totals["triangles"], 2);
}

TEST(Bom, JsonByExtensionAndAtomic) {
  const auto dir = std::filesystem::temp_directory_path() / ("zome_bom_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const ZomeModel m = fixture::gridModel(2, 2);
  writePartsList(m, (dir / "parts.json").string());
  writePartsList(m, (dir / "parts.csv").string());
  const auto j = nlohmann::json::parse(readFile((dir / "parts.json").string()));
  EXPECT_EQ(j["format"], "zome-parts");
  EXPECT_EQ(j["totals"]["balls"], 9);
  EXPECT_EQ(j["totals"]["struts"], 12);
  EXPECT_EQ(j["totals"]["panels"], 4);
  EXPECT_EQ(j["balls"]["code"], "PZB-BAL-W");
  EXPECT_EQ(j["struts"][0]["code"], "PST-B0-BLU");
  EXPECT_EQ(j["struts"][0]["count"], 12);
  EXPECT_NEAR(j["dimensions_mm"]["height"].get<double>(), 2 * b0Millimetres(), 1e-9);
  EXPECT_EQ(readFile((dir / "parts.csv").string()).rfind("section,part", 0), 0u);
  ZomeModel bad = m;
  bad.nodes[4] = bad.nodes[0];
  EXPECT_THROW(writePartsList(bad, (dir / "bad.csv").string()), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.csv"));
  size_t files = 0;
  for (auto& e : std::filesystem::directory_iterator(dir)) (void)e, ++files;
  EXPECT_EQ(files, 2u);
  std::filesystem::remove_all(dir);
}

TEST(Bom, RequireExportableNamesTheViolation) {
  auto message = [](const ZomeModel& m) {
    try {
      requireExportable(m);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message(fixture::gridModel(2, 2)), "");
  ZomeModel dup = fixture::gridModel(1, 1);
  dup.nodes.push_back(dup.nodes[0]);
  EXPECT_NE(message(dup).find("duplicate-node"), std::string::npos);
  ZomeModel range = fixture::gridModel(1, 1);
  range.panels[0][2] = 7;
  EXPECT_NE(message(range).find("bad-index"), std::string::npos);
  ZomeModel five = fixture::gridModel(1, 1);
  five.panels[0].push_back(0);
  EXPECT_NE(message(five).find("panel-size"), std::string::npos);
  // A non-convex "quad": a straight corner (two collinear b0 edges) is not a panel of P.
  ZomeModel straight;
  const Golden b0{2, 2};
  straight.nodes = {{{0, 0}, {0, 0}, {0, 0}}, {b0, {0, 0}, {0, 0}}, {2 * b0, {0, 0}, {0, 0}}, {2 * b0, b0, {0, 0}}};
  straight.panels = {{0, 1, 2, 3}};
  EXPECT_NE(message(straight).find("edge"), std::string::npos) << message(straight);
  ZomeModel three = fixture::gridModel(1, 1);
  three.panels.push_back(three.panels[0]);
  three.panels.push_back(three.panels[0]);
  EXPECT_NE(message(three).find("non-manifold-edge"), std::string::npos) << message(three);
  EXPECT_NE(message(ZomeModel{}).find("no panels"), std::string::npos);
}
