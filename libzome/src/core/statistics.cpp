#include "zome/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <utility>

namespace zome {

ModelStatistics computeStatistics(const ZomeModel& model) {
  ModelStatistics s;
  s.nodes = model.nodes.size();
  s.faces = model.panels.size();
  const int n = (int)model.nodes.size();
  std::set<std::pair<int, int>> edges;
  for (const auto& panel : model.panels) {
    if (panel.size() == 3) ++s.triangles;
    if (panel.size() == 4) ++s.quads;
    for (size_t k = 0; k < panel.size(); ++k) {
      const int a = panel[k], b = panel[(k + 1) % panel.size()];
      if (a < 0 || b < 0 || a >= n || b >= n || a == b) continue;
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  }
  const Lattice& L = Lattice::instance();
  size_t byColor[3] = {0, 0, 0};
  for (const auto& [a, b] : edges) {
    const auto strut = L.strutFor(model.nodes[b] - model.nodes[a]);
    if (!strut) {
      ++s.nonStrutEdges;
      continue;
    }
    ++s.struts;
    const StrutKind kind = L.kind(*strut);
    ++s.strutsByKind[kind.index()];
    ++byColor[(int)kind.color];
  }
  if (s.triangles > 0)
    s.quadTriRatio = (double)s.quads / (double)s.triangles;
  else
    s.quadTriRatio = s.quads > 0 ? std::numeric_limits<double>::infinity() : 0.0;
  if (s.struts > 0) {
    s.percentBlue = 100.0 * (double)byColor[(int)Color::Blue] / (double)s.struts;
    s.percentYellow = 100.0 * (double)byColor[(int)Color::Yellow] / (double)s.struts;
    s.percentRed = 100.0 * (double)byColor[(int)Color::Red] / (double)s.struts;
  }
  return s;
}

namespace {
StrutKind kindOfIndex(int i) { return {(Color)(i / 3), i % 3}; }

std::string fixed(double v, int digits) {
  if (std::isinf(v)) return "inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}
}  // namespace

nlohmann::json ModelStatistics::toJson() const {
  nlohmann::json kinds = nlohmann::json::object();
  for (int i = 0; i < kNumStrutKinds; ++i) kinds[kindOfIndex(i).name()] = strutsByKind[i];
  nlohmann::json j = {{"nodes", nodes},
                      {"faces", faces},
                      {"triangles", triangles},
                      {"quads", quads},
                      {"struts", struts},
                      {"non_strut_edges", nonStrutEdges},
                      {"struts_by_kind", kinds},
                      {"percent_red", percentRed},
                      {"percent_blue", percentBlue},
                      {"percent_yellow", percentYellow}};
  j["quad_tri_ratio"] = std::isfinite(quadTriRatio) ? nlohmann::json(quadTriRatio) : nlohmann::json(nullptr);
  return j;
}

std::string ModelStatistics::toText() const {
  std::string t = "nodes " + std::to_string(nodes) + ", faces " + std::to_string(faces) + " (triangles " +
                  std::to_string(triangles) + ", quads " + std::to_string(quads) + "), quad:tri " +
                  fixed(quadTriRatio, 2) + "\n";
  t += "struts " + std::to_string(struts) + ":";
  for (int i = 0; i < kNumStrutKinds; ++i) t += " " + kindOfIndex(i).name() + " " + std::to_string(strutsByKind[i]);
  if (nonStrutEdges > 0) t += " (+" + std::to_string(nonStrutEdges) + " edges that are not struts)";
  t += "\n%r/%b/%y " + fixed(percentRed, 1) + "/" + fixed(percentBlue, 1) + "/" + fixed(percentYellow, 1);
  return t;
}

}  // namespace zome
