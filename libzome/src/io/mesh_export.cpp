#include "zome/io/mesh_export.hpp"

#include <cstdio>
#include <map>
#include <sstream>

#include "zome/error.hpp"
#include "zome/io/atomic_file.hpp"
#include "zome/io/bom.hpp"
#include "zome/panels.hpp"

namespace zome::io {

void MeshExportOptions::validate() const {
  if (precision < 3 || precision > 17)
    throw OptionsError("MeshExportOptions.precision = " + std::to_string(precision) + " is outside 3..17");
}

namespace {

struct PanelInfo {
  int panelClass = -1;
  int corners = 0;
  Rgb color;
  std::string material;
};

std::vector<PanelInfo> panelInfo(const ZomeModel& model, const MeshExportOptions& options) {
  const PanelTable& table = PanelTable::instance();
  std::vector<PanelInfo> out;
  out.reserve(model.panels.size());
  for (const auto& panel : model.panels) {
    std::vector<GVec3> corners;
    for (int v : panel) corners.push_back(model.nodes[v]);
    PanelInfo info;
    info.panelClass = table.classify(corners);
    info.corners = (int)panel.size();
    info.color = panelColor(options.coloring, info.panelClass, info.corners);
    if (options.coloring == PanelColoring::ByClass && info.panelClass >= 0)
      info.material = table.panelClass(info.panelClass).name;
    else
      info.material = info.corners == 3 ? "triangle" : "quad";
    out.push_back(info);
  }
  return out;
}

std::string num(double v, int precision) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

std::string vertexLine(const ZomeModel& model, int i, const MeshExportOptions& options) {
  const Eigen::Vector3d p = options.world ? model.worldPosition(i) : model.nodes[i].toDouble();
  return num(p.x(), options.precision) + " " + num(p.y(), options.precision) + " " + num(p.z(), options.precision);
}

void prepare(const ZomeModel& model, const MeshExportOptions& options) {
  options.validate();
  requireExportable(model);
}

std::string baseName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

std::string mtlPathFor(const std::string& objPath) {
  const size_t slash = objPath.find_last_of('/');
  const size_t dot = objPath.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return objPath + ".mtl";
  return objPath.substr(0, dot) + ".mtl";
}

std::string objText(const ZomeModel& model, const MeshExportOptions& options, const std::string& mtlName) {
  prepare(model, options);
  const std::vector<PanelInfo> info = panelInfo(model, options);
  std::ostringstream out;
  out << "# libzome panel mesh: " << model.nodes.size() << " vertices, " << model.panels.size() << " panels\n";
  if (!mtlName.empty()) out << "mtllib " << mtlName << "\n";
  for (size_t i = 0; i < model.nodes.size(); ++i) out << "v " << vertexLine(model, (int)i, options) << "\n";
  // Group faces by material (stable: first appearance), keeping panel order inside a group.
  std::map<std::string, std::vector<size_t>> groups;
  std::vector<std::string> order;
  for (size_t p = 0; p < info.size(); ++p) {
    auto& g = groups[info[p].material];
    if (g.empty()) order.push_back(info[p].material);
    g.push_back(p);
  }
  for (const std::string& m : order) {
    out << "usemtl " << m << "\n";
    for (size_t p : groups[m]) {
      out << "f";
      for (int v : model.panels[p]) out << " " << v + 1;
      out << "\n";
    }
  }
  return out.str();
}

std::string mtlText(const ZomeModel& model, const MeshExportOptions& options) {
  prepare(model, options);
  const std::vector<PanelInfo> info = panelInfo(model, options);
  std::map<std::string, Rgb> materials;
  std::vector<std::string> order;
  for (const PanelInfo& i : info)
    if (materials.emplace(i.material, i.color).second) order.push_back(i.material);
  std::ostringstream out;
  out << "# libzome panel materials\n";
  for (const std::string& m : order) {
    const Rgb c = materials[m];
    out << "newmtl " << m << "\nKa 0 0 0\nKd " << num(c.rf(), 4) << " " << num(c.gf(), 4) << " " << num(c.bf(), 4)
        << "\nKs 0 0 0\nd 1\nillum 1\n";
  }
  return out.str();
}

// Face lines "n i j k ... r g b": the same in PLY (list + colour properties) and colour OFF.
static void writeColouredFaces(std::ostream& out, const ZomeModel& model, const std::vector<PanelInfo>& info) {
  for (size_t p = 0; p < model.panels.size(); ++p) {
    out << model.panels[p].size();
    for (int v : model.panels[p]) out << " " << v;
    out << " " << (int)info[p].color.r << " " << (int)info[p].color.g << " " << (int)info[p].color.b << "\n";
  }
}

std::string plyText(const ZomeModel& model, const MeshExportOptions& options) {
  prepare(model, options);
  const std::vector<PanelInfo> info = panelInfo(model, options);
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\ncomment libzome panel mesh\n"
      << "element vertex " << model.nodes.size() << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "element face " << model.panels.size() << "\nproperty list uchar int vertex_indices\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  for (size_t i = 0; i < model.nodes.size(); ++i) out << vertexLine(model, (int)i, options) << "\n";
  writeColouredFaces(out, model, info);
  return out.str();
}

std::string offText(const ZomeModel& model, const MeshExportOptions& options) {
  prepare(model, options);
  const std::vector<PanelInfo> info = panelInfo(model, options);
  std::ostringstream out;
  out << "OFF\n" << model.nodes.size() << " " << model.panels.size() << " 0\n";
  for (size_t i = 0; i < model.nodes.size(); ++i) out << vertexLine(model, (int)i, options) << "\n";
  writeColouredFaces(out, model, info);
  return out.str();
}

void writeObj(const ZomeModel& model, const std::string& path, const MeshExportOptions& options) {
  const std::string mtlPath = mtlPathFor(path);
  const std::string obj = objText(model, options, baseName(mtlPath));
  const std::string mtl = mtlText(model, options);
  writeFileAtomically(mtlPath, mtl);
  writeFileAtomically(path, obj);
}

void writePly(const ZomeModel& model, const std::string& path, const MeshExportOptions& options) {
  writeFileAtomically(path, plyText(model, options));
}

void writeOff(const ZomeModel& model, const std::string& path, const MeshExportOptions& options) {
  writeFileAtomically(path, offText(model, options));
}

}  // namespace zome::io
