#include "zome/io/exporters.hpp"

#include <algorithm>
#include <cctype>

#include "zome/io/atomic_file.hpp"
#include "zome/io/render.hpp"
#include "zome/io/vzome.hpp"

namespace zome::io {

void ExportOptions::validate() const {
  mesh.validate();
  solid.validate();
  sheet.validate();
}

namespace {

std::string counts(const PartsList& parts) {
  return std::to_string(parts.balls) + " balls, " + std::to_string(parts.strutTotal) + " struts, " +
         std::to_string(parts.panelTotal()) + " panels";
}

std::vector<std::string> noCompanions(const std::string&) { return {}; }
std::vector<std::string> mtlCompanion(const std::string& path) { return {mtlPathFor(path)}; }
std::function<std::string(const PartsList&, const ExportOptions&)> fixed(std::string text) {
  return [text](const PartsList&, const ExportOptions&) { return text; };
}

std::vector<ExportFormat> makeFormats() {
  std::vector<ExportFormat> f;
  f.push_back({"vzome", {".vzome"}, "F.vZome", "vZome document (native lattice coordinates)", "vZome",
               [](const ZomeModel& m, const std::string& p, const ExportOptions&) { writeVZome(m, p); }, noCompanions,
               [](const PartsList& parts, const ExportOptions&) { return "vZome: " + counts(parts); }});
  f.push_back({"obj", {".obj"}, "F.obj", "panel mesh as OBJ, with F.mtl beside it (world coordinates)",
               "Panel mesh OBJ",
               [](const ZomeModel& m, const std::string& p, const ExportOptions& o) { writeObj(m, p, o.mesh); },
               mtlCompanion, fixed("panel mesh")});
  f.push_back({"ply", {".ply"}, "F.ply", "panel mesh as PLY with per-face colours", "Panel mesh PLY",
               [](const ZomeModel& m, const std::string& p, const ExportOptions& o) { writePly(m, p, o.mesh); },
               noCompanions, fixed("panel mesh")});
  f.push_back({"off", {".off"}, "F.off", "panel mesh as OFF with per-face colours", "Panel mesh OFF",
               [](const ZomeModel& m, const std::string& p, const ExportOptions& o) { writeOff(m, p, o.mesh); },
               noCompanions, fixed("panel mesh")});
  // By extension .obj is the panel mesh: balls and struts take the double extension .struts.obj.
  f.push_back({"struts-obj", {".struts.obj"}, "F.obj", "balls and struts as solids, with F.mtl beside it",
               "Balls and struts OBJ",
               [](const ZomeModel& m, const std::string& p, const ExportOptions& o) { writeStrutsObj(m, p, o.solid); },
               mtlCompanion, [](const PartsList&, const ExportOptions& o) {
                 return std::string("balls and struts, ") +
                        (o.solid.units == SolidUnits::Millimetres ? "mm" : "world units");
               }});
  f.push_back({"bom", {".csv", ".json"}, "F.csv", "parts list; JSON if F ends in .json, CSV otherwise",
               "Parts list CSV",
               [](const ZomeModel& m, const std::string& p, const ExportOptions&) { writePartsList(m, p); },
               noCompanions, [](const PartsList& parts, const ExportOptions&) { return "parts list: " + counts(parts); }});
  f.push_back({"bom-json", {".json"}, "F.json", "parts list as JSON", "Parts list JSON",
               [](const ZomeModel& m, const std::string& p, const ExportOptions&) { writePartsListJson(m, p); },
               noCompanions, [](const PartsList& parts, const ExportOptions&) { return "parts list: " + counts(parts); }});
  f.push_back({"build-sheet", {".html", ".htm"}, "F.html", "printable build sheet (pictures, parts, assembly steps)",
               "Build sheet",
               [](const ZomeModel& m, const std::string& p, const ExportOptions& o) { writeBuildSheet(m, p, o.sheet); },
               noCompanions, fixed("build sheet")});
  f.push_back({"svg", {".svg"}, "F.svg", "a picture of the model (shaded panels, coloured struts)", "Picture SVG",
               [](const ZomeModel& m, const std::string& p, const ExportOptions&) {
                 writeFileAtomically(p, renderModelSvg(m, {}));
               },
               noCompanions, fixed("picture")});
  return f;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return (char)std::tolower(c); });
  return s;
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

const std::vector<ExportFormat>& exportFormats() {
  static const std::vector<ExportFormat> formats = makeFormats();
  return formats;
}

const ExportFormat* findExportFormat(const std::string& key) {
  for (const ExportFormat& f : exportFormats())
    if (f.key == key) return &f;
  return nullptr;
}

const ExportFormat* exportFormatForPath(const std::string& path) {
  const std::string name = lower(path);
  if (endsWith(name, ".zome.json")) return nullptr;
  // "bom" also takes .json (as JSON) on the command line, but by extension .json means bom-json.
  // The longest matching extension wins (".struts.obj" over ".obj"), then table order.
  const ExportFormat* best = nullptr;
  size_t bestLength = 0;
  for (const ExportFormat& f : exportFormats()) {
    if (f.key == "bom" && endsWith(name, ".json")) continue;
    for (const std::string& ext : f.extensions)
      if (endsWith(name, ext) && ext.size() > bestLength) {
        best = &f;
        bestLength = ext.size();
      }
  }
  return best;
}

std::string writtenMessage(const ExportFormat& format, const std::string& path, const PartsList& parts,
                           const ExportOptions& options) {
  std::string files = path;
  for (const std::string& c : format.companions(path)) files += " and " + c;
  return "wrote " + files + " (" + format.summary(parts, options) + ")";
}

}  // namespace zome::io
