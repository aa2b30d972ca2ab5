#include "repair_options.hpp"

#include <ostream>
#include <sstream>

#include "zome/error.hpp"

namespace zome::cli {

std::vector<OptionSpec> repairOptionSpecs() {
  return {{"--cut", "auto", "open a closed surface: 'auto' cuts off the bottom (-Y; else the back -Z, ...) by the "
                            "lowest plane that leaves a disk"},
          {"--cut-plane", "PX,PY,PZ,NX,NY,NZ", "remove the part behind the plane through P; the normal N points to the kept side"},
          {"--cut-vertex", "I", "keep the geodesic disk around file vertex I holding 90% of the area"},
          {"--component", "K", "keep the K-th connected component by decreasing area (default 0: the largest)"},
          {"--no-fill-holes", "", "refuse holes instead of filling them for growing (default: fill every loop but the longest)"},
          {"--strict", "", "refuse every defect instead of repairing it (default: repair and report)"}};
}

PrepareOptions repairOptions(const Args& args) {
  PrepareOptions o;
  int cuts = 0;
  for (const char* f : {"--cut", "--cut-plane", "--cut-vertex"}) cuts += args.has(f) ? 1 : 0;
  if (cuts > 1) throw OptionsError("--cut, --cut-plane and --cut-vertex exclude each other: give one");
  if (auto c = args.value("--cut")) {
    if (*c != "auto") throw OptionsError("--cut expects 'auto', got '" + *c + "' (see --cut-plane and --cut-vertex)");
    o.cut.mode = CutOptions::Mode::Auto;
  }
  if (auto p = args.value("--cut-plane")) {
    std::stringstream in(*p);
    std::string item;
    std::vector<double> v;
    while (std::getline(in, item, ',')) v.push_back(parseNumber(item, "--cut-plane"));
    if (v.size() != 6 || (*p).back() == ',')
      throw OptionsError("--cut-plane expects six numbers PX,PY,PZ,NX,NY,NZ, got '" + *p + "'");
    o.cut.mode = CutOptions::Mode::Plane;
    o.cut.planePoint = {v[0], v[1], v[2]};
    o.cut.planeNormal = {v[3], v[4], v[5]};
    if (!(o.cut.planeNormal.norm() > 0)) throw OptionsError("--cut-plane: the normal NX,NY,NZ must not be zero");
  }
  if (auto i = args.integer("--cut-vertex")) {
    if (*i < 0) throw OptionsError("--cut-vertex must be a vertex index >= 0, got " + *args.value("--cut-vertex"));
    o.cut.mode = CutOptions::Mode::Vertex;
    o.cut.vertex = (long)*i;
  }
  if (auto k = args.integer("--component")) {
    if (*k < 0) throw OptionsError("--component must be an index >= 0 (0 = the largest), got " + *args.value("--component"));
    o.component = (long)*k;
  }
  o.fillHoles = !args.has("--no-fill-holes");
  o.strict = args.has("--strict");
  return o;
}

void printRepairSteps(const PreparedSurface& prepared, std::ostream& out) {
  for (const std::string& s : prepared.steps) out << "input: " << s << "\n";
}

}  // namespace zome::cli
