#include "zome/io/bom.hpp"

#include <cstdio>
#include <map>
#include <sstream>
#include <unordered_map>

#include "zome/check.hpp"
#include "zome/error.hpp"
#include "zome/io/atomic_file.hpp"
#include "zome/panels.hpp"

namespace zome::io {

namespace {

std::string edgeName(int a, int b) { return std::to_string(a) + "→" + std::to_string(b); }

uint64_t edgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return ((uint64_t)(uint32_t)a << 32) | (uint32_t)b;
}

void checkIndices(const ZomeModel& model, size_t p) {
  const auto& panel = model.panels[p];
  const std::string where = "panel " + std::to_string(p);
  if (panel.size() != 3 && panel.size() != 4)
    throw InputError(where + ": has " + std::to_string(panel.size()) + " corners (a panel has 3 or 4)");
  for (size_t i = 0; i < panel.size(); ++i) {
    if (panel[i] < 0 || panel[i] >= (int)model.nodes.size())
      throw InputError(where + ": node index " + std::to_string(panel[i]) + " is out of range (the model has " +
                       std::to_string(model.nodes.size()) + " nodes)");
    for (size_t j = 0; j < i; ++j)
      if (panel[i] == panel[j]) throw InputError(where + ": node " + std::to_string(panel[i]) + " is used twice");
  }
}

const char* colourCode(Color c) {
  switch (c) {
    case Color::Blue: return "BLU";
    case Color::Yellow: return "YEL";
    case Color::Red: return "RED";
  }
  return "?";
}

std::string fmt(double v, const char* f = "%.2f") {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}


}  // namespace

std::string strutKindDescription(StrutKind k) {
  static const char* lengthNames[] = {"short", "medium", "long"};
  return std::string(colorName(k.color)) + " " + lengthNames[k.length];
}

std::vector<ModelStrut> modelStruts(const ZomeModel& model) {
  const Lattice& lat = Lattice::instance();
  std::vector<ModelStrut> out;
  std::unordered_map<uint64_t, int> seen;
  for (size_t p = 0; p < model.panels.size(); ++p) {
    checkIndices(model, p);
    const auto& panel = model.panels[p];
    for (size_t i = 0; i < panel.size(); ++i) {
      int a = panel[i], b = panel[(i + 1) % panel.size()];
      if (!seen.emplace(edgeKey(a, b), (int)out.size()).second) continue;
      if (a > b) std::swap(a, b);
      const auto s = lat.strutFor(model.nodes[b] - model.nodes[a]);
      if (!s)
        throw InputError("panel " + std::to_string(p) + ": edge " + edgeName(panel[i], panel[(i + 1) % panel.size()]) +
                         " is not a Zome strut");
      out.push_back({a, b, *s});
    }
  }
  return out;
}

void requireExportable(const ZomeModel& model) {
  if (model.panels.empty()) throw InputError("the model has no panels: nothing to export");
  // The one validator decides; writers never keep a second, weaker copy of its rules.
  CheckOptions options;
  options.maxPerKind = 1;
  const CheckReport report = checkModel(model, options);
  if (!report.ok()) {
    const Violation& first = report.violations.front();
    throw InputError("the model is not valid (" + std::to_string(report.total()) + " violation" +
                     (report.total() == 1 ? "" : "s") + "; first: " + first.kind + ": " + first.message +
                     "); see 'zome check'");
  }
}

std::string ballPartCode() { return "PZB-BAL-W"; }

std::string strutPartCode(StrutKind kind) { return "PST-" + kind.name() + "-" + colourCode(kind.color); }

PartsList partsList(const ZomeModel& model) {
  requireExportable(model);
  PartsList parts;
  parts.balls = (int)model.nodes.size();
  const Lattice& lat = Lattice::instance();
  for (const ModelStrut& s : modelStruts(model)) {
    ++parts.struts[lat.kind(s.strut).index()];
    ++parts.strutTotal;
  }
  const PanelTable& table = PanelTable::instance();
  std::map<int, int> perClass;
  for (const auto& panel : model.panels) {
    std::vector<GVec3> corners;
    for (int v : panel) corners.push_back(model.nodes[v]);
    ++perClass[table.classify(corners)];
    (panel.size() == 3 ? parts.triangles : parts.quads)++;
  }
  for (auto [cls, count] : perClass) {
    const PanelClass& pc = table.panelClass(cls);
    PanelCount c;
    c.panelClass = cls;
    c.name = pc.name;
    c.corners = pc.corners;
    for (size_t i = 0; i < pc.edgeKinds.size(); ++i) c.edges += (i ? " " : "") + pc.edgeKinds[i].name();
    c.count = count;
    parts.panels.push_back(c);
  }
  parts.size = physicalSize(model);
  return parts;
}

std::string partsListCsv(const PartsList& parts) {
  std::ostringstream out;
  out << "section,part,code,description,count,length_mm\n";
  out << "ball,ball," << ballPartCode() << ",white ball," << parts.balls << ",\n";
  for (int c = 0; c < 3; ++c)
    for (int l = 0; l < kNumLengths; ++l) {
      const StrutKind k{(Color)c, l};
      out << "strut," << k.name() << "," << strutPartCode(k) << "," << strutKindDescription(k) << ","
          << parts.struts[k.index()] << "," << fmt(strutMillimetres(k)) << "\n";
    }
  for (const PanelCount& p : parts.panels)
    out << "panel," << p.name << ",," << (p.corners == 3 ? "triangle " : "quad ") << p.edges << "," << p.count << ",\n";
  out << "total,balls,,," << parts.balls << ",\n";
  out << "total,struts,,," << parts.strutTotal << ",\n";
  out << "total,panels,,," << parts.panelTotal() << ",\n";
  out << "total,triangles,,," << parts.triangles << ",\n";
  out << "total,quads,,," << parts.quads << ",\n";
  out << "dimension,width,,world X extent of the ball centres,," << fmt(parts.size.widthMm(), "%.1f") << "\n";
  out << "dimension,height,,world Y extent of the ball centres,," << fmt(parts.size.heightMm(), "%.1f") << "\n";
  out << "dimension,depth,,world Z extent of the ball centres,," << fmt(parts.size.depthMm(), "%.1f") << "\n";
  out << "dimension,b0,,ball centre to ball centre of B0,," << fmt(parts.size.b0Mm) << "\n";
  return out.str();
}

nlohmann::json partsListJson(const PartsList& parts) {
  using nlohmann::json;
  json struts = json::array();
  for (int c = 0; c < 3; ++c)
    for (int l = 0; l < kNumLengths; ++l) {
      const StrutKind k{(Color)c, l};
      struts.push_back({{"part", k.name()},
                        {"code", strutPartCode(k)},
                        {"color", colorName(k.color)},
                        {"length", l},
                        {"length_mm", strutMillimetres(k)},
                        {"count", parts.struts[k.index()]}});
    }
  json panels = json::array();
  for (const PanelCount& p : parts.panels)
    panels.push_back({{"class", p.name}, {"corners", p.corners}, {"edges", p.edges}, {"count", p.count}});
  return {{"format", "zome-parts"},
          {"version", 1},
          {"balls", {{"part", "ball"}, {"code", ballPartCode()}, {"count", parts.balls}}},
          {"struts", struts},
          {"panels", panels},
          {"totals",
           {{"balls", parts.balls},
            {"struts", parts.strutTotal},
            {"panels", parts.panelTotal()},
            {"triangles", parts.triangles},
            {"quads", parts.quads}}},
          {"dimensions_mm",
           {{"width", parts.size.widthMm()},
            {"height", parts.size.heightMm()},
            {"depth", parts.size.depthMm()},
            {"b0", parts.size.b0Mm}}}};
}

std::string partsListJsonText(const PartsList& parts) { return partsListJson(parts).dump(2) + "\n"; }

void writePartsListCsv(const ZomeModel& model, const std::string& path) {
  writeFileAtomically(path, partsListCsv(partsList(model)));
}

void writePartsListJson(const ZomeModel& model, const std::string& path) {
  writeFileAtomically(path, partsListJsonText(partsList(model)));
}

void writePartsList(const ZomeModel& model, const std::string& path) {
  const bool json = path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
  if (json) writePartsListJson(model, path);
  else writePartsListCsv(model, path);
}

}  // namespace zome::io
