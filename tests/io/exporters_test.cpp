// The export table: every format the CLI offers is there once, extensions resolve to the right
// writer, and each writer produces what the format's own function produces.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <unistd.h>

#include "io/export_fixtures.hpp"
#include "zome/io/bom.hpp"
#include "zome/io/exporters.hpp"
#include "zome/io/mesh_export.hpp"
#include "zome/io/vzome.hpp"

using namespace zome;
namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST(Exporters, TableHasEveryFormatOnceInCliOrder) {
  std::vector<std::string> keys;
  for (const io::ExportFormat& f : io::exportFormats()) {
    keys.push_back(f.key);
    EXPECT_FALSE(f.extensions.empty()) << f.key;
    EXPECT_FALSE(f.description.empty()) << f.key;
    EXPECT_FALSE(f.filterName.empty()) << f.key;
    EXPECT_TRUE(f.write && f.companions && f.summary) << f.key;
    for (const std::string& e : f.extensions) EXPECT_EQ(e[0], '.') << f.key;
  }
  const std::vector<std::string> expected{"vzome", "obj", "ply", "off", "struts-obj", "bom", "bom-json", "build-sheet", "svg"};
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(io::findExportFormat("ply")->key, "ply");
  EXPECT_EQ(io::findExportFormat("nope"), nullptr);
}

TEST(Exporters, FormatByExtension) {
  auto key = [](const std::string& path) {
    const io::ExportFormat* f = io::exportFormatForPath(path);
    return f ? f->key : std::string("none");
  };
  EXPECT_EQ(key("a/b.vZome"), "vzome");
  EXPECT_EQ(key("B.VZOME"), "vzome");
  EXPECT_EQ(key("m.obj"), "obj");  // .obj is the panel mesh
  EXPECT_EQ(key("m.struts.obj"), "struts-obj");  // the longer extension wins
  EXPECT_EQ(key("M.Struts.OBJ"), "struts-obj");
  EXPECT_EQ(key("m.ply"), "ply");
  EXPECT_EQ(key("m.off"), "off");
  EXPECT_EQ(key("parts.csv"), "bom");
  EXPECT_EQ(key("parts.json"), "bom-json");
  EXPECT_EQ(key("sheet.html"), "build-sheet");
  EXPECT_EQ(key("pic.svg"), "svg");
  EXPECT_EQ(key("model.zome.json"), "none");  // the native format is not an export
  EXPECT_EQ(key("model.stl"), "none");
  EXPECT_EQ(key("noextension"), "none");
}

TEST(Exporters, WritersMatchTheFormatFunctions) {
  const ZomeModel model = fixture::gridModel(2, 1);
  const fs::path dir = fs::temp_directory_path() / ("zome_exporters_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  io::ExportOptions options;
  options.validate();
  io::findExportFormat("vzome")->write(model, (dir / "m.vZome").string(), options);
  EXPECT_EQ(slurp(dir / "m.vZome"), io::vzomeDocument(model));
  io::findExportFormat("off")->write(model, (dir / "m.off").string(), options);
  EXPECT_EQ(slurp(dir / "m.off"), io::offText(model, options.mesh));
  io::findExportFormat("bom")->write(model, (dir / "p.csv").string(), options);
  EXPECT_EQ(slurp(dir / "p.csv"), io::partsListCsv(io::partsList(model)));
  io::findExportFormat("bom-json")->write(model, (dir / "p.json").string(), options);
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "p.json")), io::partsListJson(io::partsList(model)));
  const io::ExportFormat& obj = *io::findExportFormat("obj");
  obj.write(model, (dir / "m.obj").string(), options);
  ASSERT_EQ(obj.companions((dir / "m.obj").string()).size(), 1u);
  EXPECT_TRUE(fs::exists(obj.companions((dir / "m.obj").string())[0]));
  fs::remove_all(dir);
}

TEST(Exporters, WrittenMessageNamesFilesAndCounts) {
  const io::PartsList parts = io::partsList(fixture::gridModel(2, 1));
  io::ExportOptions options;
  EXPECT_EQ(io::writtenMessage(*io::findExportFormat("vzome"), "a.vZome", parts, options),
            "wrote a.vZome (vZome: 6 balls, 7 struts, 2 panels)");
  EXPECT_EQ(io::writtenMessage(*io::findExportFormat("obj"), "a.obj", parts, options),
            "wrote a.obj and a.mtl (panel mesh)");
  options.solid.units = io::SolidUnits::Millimetres;
  EXPECT_EQ(io::writtenMessage(*io::findExportFormat("struts-obj"), "s.obj", parts, options),
            "wrote s.obj and s.mtl (balls and struts, mm)");
}

TEST(Exporters, WritersRefuseAnInvalidModel) {
  ZomeModel broken = fixture::gridModel(1, 1);
  broken.nodes[1] = broken.nodes[0];  // two nodes in one place
  const fs::path path = fs::temp_directory_path() / ("zome_exporters_bad_" + std::to_string(::getpid()) + ".vZome");
  EXPECT_THROW(io::findExportFormat("vzome")->write(broken, path.string(), {}), zome::InputError);
  EXPECT_FALSE(fs::exists(path));
}
