#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "io/export_fixtures.hpp"
#include "io/xml_scan.hpp"
#include "zome/error.hpp"
#include "zome/io/atomic_file.hpp"
#include "zome/io/bom.hpp"
#include "zome/io/vzome.hpp"

using namespace zome;
using namespace zome::io;
using zome::fixture::XmlElement;

namespace {

GVec3 parsePoint(const std::string& s) {
  std::istringstream in(s);
  std::array<int64_t, 6> c{};
  for (auto& x : c)
    if (!(in >> x)) throw std::runtime_error("bad point '" + s + "'");
  std::string rest;
  if (in >> rest) throw std::runtime_error("bad point '" + s + "'");
  return GVec3::fromCoefficients(c);
}

// What vZome would hold after replaying the edit history (the semantics of the edits we use:
// ShowPoint adds a ball, JoinPointPair a strut between two existing balls, SelectManifestation
// toggles a ball in the ordered selection, Delete removes the selected balls, Polygon makes a
// panel of the selected balls in selection order, DeselectAll clears the selection).
struct Replay {
  std::set<GVec3> balls{GVec3{}};  // vZome starts with the origin ball
  std::set<std::pair<GVec3, GVec3>> struts;
  std::vector<std::vector<GVec3>> panels;
  std::vector<GVec3> selection;
  int edits = 0;
};

Replay replay(const std::string& doc) {
  const XmlElement root = zome::fixture::parseXml(doc);
  EXPECT_EQ(root.name.substr(root.name.find(':') + 1), "vZome");
  const std::string prefix = root.name.find(':') == std::string::npos ? "" : root.name.substr(0, root.name.find(':'));
  EXPECT_EQ(root.attributes.at(prefix.empty() ? "xmlns" : "xmlns:" + prefix), "http://xml.vzome.com/vZome/4.0.0/");
  EXPECT_EQ(root.attributes.at("field"), "golden");
  const XmlElement* history = nullptr;
  for (const auto& c : root.children) {
    EXPECT_NE(c.name, "SymmetrySystem");
    if (c.name == "EditHistory") history = &c;  // unprefixed
  }
  if (!history) throw std::runtime_error("no EditHistory");
  Replay r;
  const int editNumber = std::stoi(history->attributes.at("editNumber"));
  for (const XmlElement& e : history->children) {
    ++r.edits;
    if (e.name == "ShowPoint") {
      r.balls.insert(parsePoint(e.attributes.at("point")));
    } else if (e.name == "JoinPointPair") {
      const GVec3 a = parsePoint(e.attributes.at("start")), b = parsePoint(e.attributes.at("end"));
      EXPECT_TRUE(r.balls.count(a) && r.balls.count(b)) << "strut end without a ball";
      EXPECT_TRUE(Lattice::instance().strutFor(b - a).has_value()) << "not a Zome strut: " << (b - a).toString();
      r.struts.insert({std::min(a, b), std::max(a, b)});
    } else if (e.name == "DeselectAll") {
      r.selection.clear();
    } else if (e.name == "SelectManifestation") {
      const GVec3 p = parsePoint(e.attributes.at("point"));
      EXPECT_TRUE(r.balls.count(p)) << "selecting a missing ball " << p.toString();
      auto it = std::find(r.selection.begin(), r.selection.end(), p);
      if (it == r.selection.end()) r.selection.push_back(p);
      else r.selection.erase(it);
    } else if (e.name == "Delete") {
      for (const GVec3& p : r.selection) r.balls.erase(p);
      r.selection.clear();
    } else if (e.name == "Polygon") {
      EXPECT_GE(r.selection.size(), 3u);
      r.panels.push_back(r.selection);
    } else {
      ADD_FAILURE() << "unexpected edit " << e.name;
    }
  }
  EXPECT_EQ(editNumber, r.edits) << "editNumber must count every top-level edit";
  return r;
}

void expectRoundTrip(const ZomeModel& m) {
  const Replay r = replay(vzomeDocument(m));
  const std::set<GVec3> nodes(m.nodes.begin(), m.nodes.end());
  EXPECT_EQ(r.balls, nodes);
  std::set<std::pair<GVec3, GVec3>> struts;
  for (const ModelStrut& s : modelStruts(m)) struts.insert({std::min(m.nodes[s.from], m.nodes[s.to]), std::max(m.nodes[s.from], m.nodes[s.to])});
  EXPECT_EQ(r.struts, struts);
  ASSERT_EQ(r.panels.size(), m.panels.size());
  for (size_t p = 0; p < m.panels.size(); ++p) {
    std::vector<GVec3> corners;
    for (int v : m.panels[p]) corners.push_back(m.nodes[v]);
    EXPECT_EQ(r.panels[p], corners) << "panel " << p << " (same vertices, same order)";
  }
}

}  // namespace

TEST(VZome, RoundTripGridWithNodeAtOrigin) { expectRoundTrip(fixture::gridModel(3, 2)); }

TEST(VZome, RoundTripRemovesTheOriginBallWhenItIsNoNode) {
  const ZomeModel m = fixture::gridModel(2, 2, 1);
  const std::string doc = vzomeDocument(m);
  EXPECT_NE(doc.find("<SelectManifestation point=\"0 0 0 0 0 0\"/>"), std::string::npos);
  expectRoundTrip(m);
}

TEST(VZome, RoundTripTriangleAndQuad) {
  expectRoundTrip(fixture::twoPanelModel(false));
  expectRoundTrip(fixture::twoPanelModel(true));
}

TEST(VZome, CoordinatesAreNativeNotWorld) {
  ZomeModel m = fixture::gridModel(1, 1);
  m.transform.scale = 3.0;
  m.transform.translation = {1, 2, 3};
  const std::string doc = vzomeDocument(m);
  EXPECT_NE(doc.find("<ShowPoint point=\"2 2 0 0 0 0\"/>"), std::string::npos);  // b0 along +x
  EXPECT_NE(doc.find("<JoinPointPair start=\"0 0 0 0 0 0\" end=\"2 2 0 0 0 0\"/>"), std::string::npos);
  expectRoundTrip(m);
}

TEST(VZome, CountsMatch) {
  const ZomeModel m = fixture::gridModel(4, 3);
  const std::string doc = vzomeDocument(m);
  auto count = [&](const std::string& tag) {
    size_t n = 0;
    for (size_t at = doc.find(tag); at != std::string::npos; at = doc.find(tag, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<ShowPoint "), m.nodes.size());
  EXPECT_EQ(count("<JoinPointPair "), modelStruts(m).size());
  EXPECT_EQ(count("<Polygon>"), m.panels.size());
  EXPECT_EQ(modelStruts(m).size(), 4u * 4 + 3 * 5);
}

TEST(VZome, RefusesInvalidModelsAndWritesNothing) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("zome_vzome_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "bad.vZome").string();
  ZomeModel bad = fixture::gridModel(1, 1);
  bad.nodes[2].x = Golden{5, 0};  // the quad's edges are no longer struts
  try {
    writeVZome(bad, path);
    ADD_FAILURE() << "accepted an invalid model";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("non-strut-edge"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir)) << "no file and no temporary file may be left";
  ZomeModel empty;
  EXPECT_THROW(writeVZome(empty, path), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  writeVZome(fixture::gridModel(1, 1), path);
  size_t files = 0;
  for (auto& e : std::filesystem::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(e.path().filename(), "bad.vZome");
  }
  EXPECT_EQ(files, 1u);
  expectRoundTrip(fixture::gridModel(1, 1));
  std::filesystem::remove_all(dir);
}

TEST(VZome, DocsExampleIsCurrent) {
  // docs/examples/ keeps one small example; it must be what the exporter writes today.
  const std::string path = std::string(ZOME_SOURCE_DIR) + "/docs/examples/grid-2x1.vZome";
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  EXPECT_EQ(readFile(path), vzomeDocument(fixture::gridModel(2, 1)));
}
