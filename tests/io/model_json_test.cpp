// The native model format: exact round trips, deterministic text, strict rejection of bad files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <unistd.h>

#include "zome/error.hpp"
#include "zome/io/atomic_file.hpp"
#include "zome/io/model_json.hpp"

namespace fs = std::filesystem;
using namespace zome;
using nlohmann::json;

namespace {

std::string examplePath() { return std::string(ZOME_TEST_DATA) + "/models/example.zome.json"; }

/// A scratch folder per test process, removed at exit.
struct ScratchDir {
  fs::path dir = fs::temp_directory_path() / ("zome_model_json_test_" + std::to_string(::getpid()));
  ScratchDir() { fs::create_directories(dir); }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

std::string scratchPath(const std::string& name) {
  static ScratchDir scratch;
  return (scratch.dir / name).string();
}

ZomeModel sampleModel() {
  ZomeModel m;
  const double a = 36.0 * M_PI / 180.0;
  m.transform.scale = 0.1;  // not exactly representable: must still round-trip bit for bit
  m.transform.rotation << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  m.transform.translation = {1.0 / 3.0, -2.5, 1e-17};
  m.nodes = {GVec3::fromCoefficients({0, 0, 0, 0, 0, 0}), GVec3::fromCoefficients({2, 2, 0, 0, 0, 0}),
             GVec3::fromCoefficients({1, 1, 1, 1, 1, 1}), GVec3::fromCoefficients({2, 2, 2, 2, 0, 0}),
             GVec3::fromCoefficients({std::numeric_limits<int64_t>::max(), std::numeric_limits<int64_t>::min(), -7, 3, 0, -1})};
  m.panels = {{0, 1, 3, 2}, {1, 0, 2}, {4, 0, 1}};
  m.extra["parameters"] = {{"alpha", 2.0 / 3.0}, {"max_depth", 5}};
  m.extra["history"] = json::array({"grown", "repaired"});
  m.extra["name"] = "sample \"model\" é";
  return m;
}

void expectSameModel(const ZomeModel& a, const ZomeModel& b) {
  EXPECT_EQ(a.transform.scale, b.transform.scale);
  EXPECT_EQ(a.transform.rotation, b.transform.rotation);
  EXPECT_EQ(a.transform.translation, b.transform.translation);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.panels, b.panels);
  EXPECT_EQ(a.extra, b.extra);
}

/// The message of the InputError thrown when reading `text` ("" if it is accepted).
std::string rejection(const std::string& text) {
  try {
    io::modelFromText(text, "m.zome.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// The example file's JSON with one change applied.
std::string exampleWith(const std::function<void(json&)>& change) {
  json j = json::parse(io::readFile(examplePath()));
  change(j);
  return j.dump();
}

}  // namespace

TEST(ModelJson, RoundTripIsExact) {
  const ZomeModel m = sampleModel();
  const std::string path = scratchPath("sample.zome.json");
  io::writeModel(m, path);
  const ZomeModel back = io::readModel(path);
  expectSameModel(m, back);
  expectSameModel(m, io::modelFromJson(io::modelToJson(m), "memory"));
}

TEST(ModelJson, OutputIsDeterministicAndOneRecordPerLine) {
  const ZomeModel m = sampleModel();
  const std::string text = io::modelToText(m);
  EXPECT_EQ(text, io::modelToText(m));
  EXPECT_EQ(text, io::modelToText(io::modelFromText(text, "memory")));  // a fixed point
  const std::string a = scratchPath("a.zome.json"), b = scratchPath("b.zome.json");
  io::writeModel(m, a);
  io::writeModel(io::readModel(a), b);
  EXPECT_EQ(io::readFile(a), io::readFile(b));
  EXPECT_NE(text.find("\n    [2, 2, 0, 0, 0, 0],\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n    [1, 0, 2],\n"), std::string::npos) << text;
  // Further keys follow the reserved ones, sorted by name.
  EXPECT_LT(text.find("\"panels\""), text.find("\"history\""));
  EXPECT_LT(text.find("\"history\""), text.find("\"name\""));
  EXPECT_LT(text.find("\"name\""), text.find("\"parameters\""));
  // The text is plain JSON too.
  EXPECT_EQ(json::parse(text), io::modelToJson(m));
}

TEST(ModelJson, ExampleFileIsCanonicalAndReadable) {
  const std::string text = io::readFile(examplePath());
  const ZomeModel m = io::readModel(examplePath());
  ASSERT_EQ(m.nodes.size(), 5u);
  ASSERT_EQ(m.panels.size(), 2u);
  EXPECT_EQ(m.nodes[1], GVec3::fromCoefficients({2, 2, 0, 0, 0, 0}));  // b0 along +x
  EXPECT_EQ(m.panels[0], (std::vector<int>{0, 1, 3, 4}));
  EXPECT_EQ(m.transform.scale, 0.05);
  EXPECT_EQ(m.extra["statistics"]["quads"], 1);
  // world = translation + scale · rotation · node: b0 = 2 + 2φ lattice units.
  EXPECT_NEAR(m.worldPosition(1).x(), 0.05 * (2 + 2 * 1.6180339887498949), 1e-15);
  EXPECT_EQ(m.worldPosition(1).z(), 0.25);
  EXPECT_EQ(io::modelToText(m), text);
}

TEST(ModelJson, EmptyModelRoundTrips) {
  ZomeModel m;
  const std::string text = io::modelToText(m);
  EXPECT_NE(text.find("\"nodes\": [],"), std::string::npos) << text;
  expectSameModel(m, io::modelFromText(text, "empty"));
}

TEST(ModelJson, RejectsMalformedFilesNamingTheField) {
  const struct {
    std::function<void(json&)> change;
    const char* expected;
  } cases[] = {
      {[](json& j) { j["panels"] = {{0, 1, 2}, {0, 1, 3}, {1, 2, 3}, {0, 17, 2}}; j["nodes"] = json::array(); for (int i = 0; i < 12; ++i) j["nodes"].push_back({i, 0, 0, 0, 0, 0}); },
       "m.zome.json: panels[3][1]: index 17 out of range (12 nodes)"},
      {[](json& j) { j.erase("format"); }, "m.zome.json: format: missing"},
      {[](json& j) { j["format"] = "vZome"; }, "format: expected \"zome-mesh\""},
      {[](json& j) { j["format"] = 3; }, "format: expected the string"},
      {[](json& j) { j["version"] = 2; }, "version: 2 is newer than this program reads (1)"},
      {[](json& j) { j["version"] = "1"; }, "version: expected an integer, got string \"1\""},
      {[](json& j) { j["version"] = 0; }, "version: must be 1"},
      {[](json& j) { j.erase("transform"); }, "transform: missing"},
      {[](json& j) { j["transform"].erase("rotation"); }, "transform.rotation: missing"},
      {[](json& j) { j["transform"]["skew"] = 1; }, "transform.skew: unknown key"},
      {[](json& j) { j["transform"]["scale"] = 0; }, "transform.scale: must be positive"},
      {[](json& j) { j["transform"]["scale"] = -2.0; }, "transform.scale: must be positive"},
      {[](json& j) { j["transform"]["scale"] = "big"; }, "transform.scale: expected a number, got string"},
      {[](json& j) { j["transform"]["scale"] = std::numeric_limits<double>::infinity(); }, "transform.scale: expected a number, got null"},
      {[](json& j) { j["transform"]["rotation"][0][0] = 1.1; }, "transform.rotation: not orthonormal"},
      {[](json& j) { j["transform"]["rotation"][2][2] = -1.0; }, "transform.rotation: not a proper rotation (determinant -1.0"},
      {[](json& j) { j["transform"]["rotation"].erase(2); }, "transform.rotation: expected 3 entries, got 2"},
      {[](json& j) { j["transform"]["rotation"][1] = {0, 1}; }, "transform.rotation[1]: expected 3 entries, got 2"},
      {[](json& j) { j["transform"]["translation"][2] = true; }, "transform.translation[2]: expected a number, got boolean"},
      {[](json& j) { j["nodes"] = {{"a", 1}}; }, "nodes: expected an array, got object"},
      {[](json& j) { j["nodes"][1] = {2, 2, 0, 0, 0}; }, "nodes[1]: expected 6 entries, got 5"},
      {[](json& j) { j["nodes"][1][3] = 1.5; }, "nodes[1][3]: expected an integer, got 1.5"},
      {[](json& j) { j["nodes"][1][3] = 2.0; }, "nodes[1][3]: expected an integer, got 2.0"},
      {[](json& j) { j["nodes"][1][0] = 1e30; }, "nodes[1][0]: integer 1e+30 is out of the 64-bit range"},
      {[](json& j) { j["nodes"][2][5] = (uint64_t)1 << 63; }, "nodes[2][5]: integer 9223372036854775808 is out of the 64-bit range"},
      {[](json& j) { j["nodes"][0] = nullptr; }, "nodes[0]: expected an array, got null"},
      {[](json& j) { j["panels"][1] = {0, 1}; }, "panels[1]: expected 3 or 4 entries, got 2"},
      {[](json& j) { j["panels"][1] = {0, 1, 2, 3, 4}; }, "panels[1]: expected 3 or 4 entries, got 5"},
      {[](json& j) { j["panels"][0][2] = 0; }, "panels[0][2]: node 0 appears twice in the panel"},
      {[](json& j) { j["panels"][1][0] = -1; }, "panels[1][0]: index -1 out of range (5 nodes)"},
      {[](json& j) { j["panels"][1][0] = "1"; }, "panels[1][0]: expected an integer, got string"},
      {[](json& j) { j.erase("panels"); }, "panels: missing"},
      {[](json& j) { j = json::array({j}); }, "(top level): expected an object, got array"},
  };
  for (const auto& c : cases) {
    const std::string msg = rejection(exampleWith(c.change));
    EXPECT_NE(msg.find(c.expected), std::string::npos) << "expected '" << c.expected << "', got '" << msg << "'";
    EXPECT_EQ(msg.rfind("m.zome.json: ", 0), 0u) << msg;
  }
}

TEST(ModelJson, RejectsTextThatIsNotJson) {
  EXPECT_NE(rejection("").find("m.zome.json: not valid JSON"), std::string::npos);
  EXPECT_NE(rejection("{\"format\": \"zome-mesh\",").find("not valid JSON"), std::string::npos);
  EXPECT_NE(rejection("hello").find("line 1"), std::string::npos);
  // A number no double holds is nlohmann's out_of_range, not a parse_error: it must still be an
  // InputError (the fuzzer found it escaping as an uncaught exception).
  const std::string overflow = rejection("{\"nodes\": [[1e400]]}");
  EXPECT_NE(overflow.find("m.zome.json: not valid JSON: number overflow"), std::string::npos) << overflow;
  try {
    io::readModel(scratchPath("missing.zome.json"));
    ADD_FAILURE() << "a missing file was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.zome.json"), std::string::npos);
  }
}

TEST(ModelJson, RefusesToWriteWhatItWouldNotRead) {
  ZomeModel m = sampleModel();
  m.extra["nodes"] = 1;
  EXPECT_THROW(io::modelToText(m), Error);
  m = sampleModel();
  m.panels.push_back({0, 1, 99});
  EXPECT_THROW(io::modelToJson(m), Error);
  m = sampleModel();
  m.transform.scale = std::nan("");
  EXPECT_THROW(io::writeModel(m, scratchPath("never.zome.json")), Error);
  EXPECT_FALSE(fs::exists(scratchPath("never.zome.json")));
  m = sampleModel();
  m.transform.rotation(0, 0) = -m.transform.rotation(0, 0);
  m.transform.rotation(1, 0) = -m.transform.rotation(1, 0);
  m.transform.rotation(2, 0) = -m.transform.rotation(2, 0);  // a reflection
  EXPECT_THROW(io::modelToText(m), Error);
}
