#include "zome/io/build_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "zome/error.hpp"
#include "zome/io/atomic_file.hpp"
#include "zome/io/physical.hpp"
#include "zome/io/render.hpp"
#include "zome/lattice.hpp"
#include "zome/panels.hpp"

namespace zome::io {

void BuildSheetOptions::validate() const {
  auto range = [](const char* field, int v, int lo, int hi) {
    if (v < lo || v > hi)
      throw OptionsError(std::string("BuildSheetOptions.") + field + " = " + std::to_string(v) + " is outside " +
                         std::to_string(lo) + ".." + std::to_string(hi));
  };
  range("strutsPerStep", strutsPerStep, 1, 50);
  range("pictureWidth", pictureWidth, 100, 4000);
  range("pictureHeight", pictureHeight, 100, 4000);
  range("stepPicture", stepPicture, 60, 1000);
  range("maxStepPictures", maxStepPictures, 0, 100000);
}

namespace {

uint64_t edgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return ((uint64_t)(uint32_t)a << 32) | (uint32_t)b;
}

// Panel order keys: arrival time of the last corner, if the model records node arrivals.
bool arrivalKeys(const ZomeModel& model, std::vector<double>& key) {
  const auto it = model.extra.find("node_arrival");
  if (it == model.extra.end() || !it->is_array() || it->size() != model.nodes.size()) return false;
  std::vector<double> arrival;
  for (const auto& v : *it) {
    if (!v.is_number()) return false;
    arrival.push_back(v.get<double>());
    if (!std::isfinite(arrival.back())) return false;
  }
  key.assign(model.panels.size(), 0);
  for (size_t p = 0; p < model.panels.size(); ++p) {
    double k = -std::numeric_limits<double>::infinity();
    for (int v : model.panels[p]) k = std::max(k, arrival[v]);
    key[p] = k;
  }
  return true;
}

// Breadth-first distance over panels sharing an edge, from panel 0 (other components follow,
// each from its lowest panel).
std::vector<double> bfsKeys(const ZomeModel& model) {
  std::unordered_map<uint64_t, std::vector<int>> byEdge;
  for (size_t p = 0; p < model.panels.size(); ++p) {
    const auto& panel = model.panels[p];
    for (size_t i = 0; i < panel.size(); ++i) byEdge[edgeKey(panel[i], panel[(i + 1) % panel.size()])].push_back((int)p);
  }
  std::vector<double> key(model.panels.size(), -1);
  double offset = 0;
  for (size_t start = 0; start < model.panels.size(); ++start) {
    if (key[start] >= 0) continue;
    std::deque<int> queue{(int)start};
    key[start] = offset;
    double last = offset;
    while (!queue.empty()) {
      const int p = queue.front();
      queue.pop_front();
      last = std::max(last, key[p]);
      const auto& panel = model.panels[p];
      for (size_t i = 0; i < panel.size(); ++i)
        for (int q : byEdge[edgeKey(panel[i], panel[(i + 1) % panel.size()])])
          if (key[q] < 0) {
            key[q] = key[p] + 1;
            queue.push_back(q);
          }
    }
    offset = last + 1;
  }
  return key;
}


std::string partName(const ModelStrut& s) { return Lattice::instance().kind(s.strut).name(); }

}  // namespace

AssemblyPlan planAssembly(const ZomeModel& model, int strutsPerStep) {
  if (strutsPerStep < 1 || strutsPerStep > 50)
    throw OptionsError("strutsPerStep = " + std::to_string(strutsPerStep) + " is outside 1..50");
  requireExportable(model);
  AssemblyPlan plan;
  plan.struts = modelStruts(model);
  std::unordered_map<uint64_t, int> strutOf;
  for (size_t i = 0; i < plan.struts.size(); ++i) strutOf[edgeKey(plan.struts[i].from, plan.struts[i].to)] = (int)i;

  std::vector<double> key;
  if (arrivalKeys(model, key)) plan.order = "node_arrival";
  else {
    key = bfsKeys(model);
    plan.order = "distance from panel 0";
  }
  std::vector<int> panelOrder(model.panels.size());
  std::iota(panelOrder.begin(), panelOrder.end(), 0);
  std::stable_sort(panelOrder.begin(), panelOrder.end(), [&](int a, int b) { return key[a] < key[b]; });

  // Remaining struts per panel, to know when a panel closes.
  std::vector<std::vector<int>> panelStruts(model.panels.size());
  std::vector<std::vector<int>> panelsOfStrut(plan.struts.size());
  for (size_t p = 0; p < model.panels.size(); ++p) {
    const auto& panel = model.panels[p];
    for (size_t i = 0; i < panel.size(); ++i) {
      const int s = strutOf.at(edgeKey(panel[i], panel[(i + 1) % panel.size()]));
      panelStruts[p].push_back(s);
      panelsOfStrut[s].push_back((int)p);
    }
  }
  std::vector<int> missing(model.panels.size());
  for (size_t p = 0; p < model.panels.size(); ++p) missing[p] = (int)panelStruts[p].size();

  plan.ballNumber.assign(model.nodes.size(), 0);
  std::vector<char> built(plan.struts.size(), 0);
  int nextBall = 1;
  AssemblyStep step;
  auto closeStep = [&]() {
    if (!step.struts.empty()) plan.steps.push_back(step);
    step = AssemblyStep{};
  };
  auto place = [&](int node) {
    if (plan.ballNumber[node] == 0) {
      plan.ballNumber[node] = nextBall++;
      step.newBalls.push_back(node);
    }
  };
  for (int p : panelOrder) {
    std::vector<int> pending;
    for (int s : panelStruts[p])
      if (!built[s]) pending.push_back(s);
    while (!pending.empty()) {
      // Add a strut that hangs on a ball already placed, so the model always stays one piece.
      size_t pick = 0;
      for (size_t i = 0; i < pending.size(); ++i) {
        const ModelStrut& m = plan.struts[pending[i]];
        if (plan.ballNumber[m.from] || plan.ballNumber[m.to]) {
          pick = i;
          break;
        }
      }
      const int s = pending[pick];
      pending.erase(pending.begin() + (long)pick);
      built[s] = 1;
      const ModelStrut& m = plan.struts[s];
      // Number the ball already in place first, then the new one.
      if (plan.ballNumber[m.to] && !plan.ballNumber[m.from]) {
        place(m.to);
        place(m.from);
      } else {
        place(m.from);
        place(m.to);
      }
      step.struts.push_back(s);
      bool closedPanel = false;
      for (int q : panelsOfStrut[s])
        if (--missing[q] == 0) {
          step.completedPanels.push_back(q);
          closedPanel = true;
        }
      const int n = (int)step.struts.size();
      if (n >= strutsPerStep || (closedPanel && n >= strutsPerStep - 2 && n >= 2)) closeStep();
    }
  }
  closeStep();
  return plan;
}

std::string buildSheetHtml(const ZomeModel& model, const BuildSheetOptions& options) {
  options.validate();
  const PartsList parts = partsList(model);  // refuses an invalid model
  const AssemblyPlan plan = planAssembly(model, options.strutsPerStep);
  const Lattice& lat = Lattice::instance();
  const PanelTable& table = PanelTable::instance();

  std::vector<Eigen::Vector3d> world(model.nodes.size());
  for (size_t i = 0; i < model.nodes.size(); ++i) world[i] = model.worldPosition((int)i);
  const View orientation = modelOrientation(model);
  const View overview = fitView(orientation, world, options.pictureWidth, options.pictureHeight, 0.04);
  RenderOptions ro;
  ro.width = options.pictureWidth;
  ro.height = options.pictureHeight;
  ro.coloring = options.coloring;
  Scene scene = modelScene(model, ro, overview);
  if (model.nodes.size() <= 80)
    for (size_t i = 0; i < model.nodes.size(); ++i) scene.discs[i].label = std::to_string(plan.ballNumber[i]);

  std::ostringstream out;
  const std::string title = escapeXml(options.title);
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << title << " — build sheet</title>\n"
      << "<style>\n"
         "body{font-family:sans-serif;margin:1.5em;color:#111}\n"
         "h1{margin:0 0 .2em 0}h2{margin-top:1.2em;border-bottom:1px solid #999}\n"
         "table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #bbb;padding:2px 8px;text-align:left}\n"
         "td.n,th.n{text-align:right}\n"
         ".swatch{display:inline-block;width:1.6em;height:.6em;vertical-align:middle;border:1px solid #555}\n"
         ".steps{display:flex;flex-wrap:wrap;gap:12px}\n"
         ".step{border:1px solid #999;padding:6px;width:" << options.stepPicture + 220 << "px;display:flex;gap:8px;"
         "break-inside:avoid;page-break-inside:avoid}\n"
         ".step h3{margin:0 0 4px 0;font-size:1em}.step ol{margin:0;padding-left:1.4em;font-size:.9em}\n"
         ".step p{margin:4px 0 0 0;font-size:.85em}\n"
         "@media print{body{margin:0}.overview{break-after:page;page-break-after:always}}\n"
         "</style>\n</head>\n<body>\n";
  out << "<div class=\"overview\">\n<h1>" << title << "</h1>\n";
  out << "<p>" << parts.balls << " balls, " << parts.strutTotal << " struts, " << parts.panelTotal() << " panels ("
      << parts.triangles << " triangles, " << parts.quads << " quads). Built from Zometool parts it measures "
      << formatMillimetres(parts.size.widthMm()) << " wide (X) × " << formatMillimetres(parts.size.heightMm())
      << " high (Y) × " << formatMillimetres(parts.size.depthMm()) << " deep (Z), ball centre to ball centre; a B0 strut is "
      << formatMillimetres(parts.size.b0Mm) << ".</p>\n";
  out << renderSvg(scene, overview, false);

  out << "<h2>Parts list</h2>\n<table>\n<tr><th>part</th><th>code</th><th>description</th><th class=\"n\">length</th><th class=\"n\">count</th></tr>\n";
  out << "<tr><td>ball</td><td>" << ballPartCode() << "</td><td>white ball</td><td></td><td class=\"n\">" << parts.balls
      << "</td></tr>\n";
  for (int c = 0; c < 3; ++c)
    for (int l = 0; l < kNumLengths; ++l) {
      const StrutKind k{(Color)c, l};
      if (parts.struts[k.index()] == 0) continue;
      out << "<tr><td><span class=\"swatch\" style=\"background:" << strutColor(k.color).hex() << "\"></span> " << k.name()
          << "</td><td>" << strutPartCode(k) << "</td><td>" << colorName(k.color) << " " << (l == 0 ? "short" : l == 1 ? "medium" : "long")
          << "</td><td class=\"n\">" << formatMillimetres(strutMillimetres(k)) << "</td><td class=\"n\">" << parts.struts[k.index()]
          << "</td></tr>\n";
    }
  out << "<tr><th colspan=\"4\">struts in all</th><th class=\"n\">" << parts.strutTotal << "</th></tr>\n</table>\n";
  out << "<p>Lengths are ball centre to ball centre.</p>\n";
  out << "<table>\n<tr><th>panel</th><th>shape</th><th>edges</th><th class=\"n\">count</th></tr>\n";
  for (const PanelCount& p : parts.panels)
    out << "<tr><td>" << p.name << "</td><td>" << (p.corners == 3 ? "triangle" : "quad") << "</td><td>" << p.edges
        << "</td><td class=\"n\">" << p.count << "</td></tr>\n";
  out << "<tr><th colspan=\"3\">panels in all</th><th class=\"n\">" << parts.panelTotal() << "</th></tr>\n</table>\n</div>\n";

  out << "<h2>Assembly</h2>\n<p>" << plan.steps.size() << " steps, in order of "
      << (plan.order == "node_arrival" ? "growth (the order the model was grown in)" : "distance from the first panel")
      << ". Number each ball as it is first used (a sticker or a marker on a strut end helps). Each strut runs between two "
         "numbered balls; in the pictures the struts of the step are outlined in black, the parts already built are "
         "faint.</p>\n<div class=\"steps\">\n";

  const double b0World = Lattice::b0Length() * model.transform.scale;
  std::vector<char> built(plan.struts.size(), 0);
  std::vector<char> closed(model.panels.size(), 0);
  for (size_t k = 0; k < plan.steps.size(); ++k) {
    const AssemblyStep& st = plan.steps[k];
    out << "<div class=\"step\">";
    if ((int)k < options.maxStepPictures) {
      // Close-up around this step's struts, in the overview's orientation.
      double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
      for (int s : st.struts)
        for (int node : {plan.struts[s].from, plan.struts[s].to}) {
          const double x = world[node].dot(orientation.right), y = world[node].dot(orientation.up);
          x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
      View v = orientation;
      v.width = v.height = options.stepPicture;
      const double extent = std::max({x1 - x0, y1 - y0, 3.0 * b0World});
      v.pixelsPerUnit = options.stepPicture * 0.8 / extent;
      v.centre = {(x0 + x1) / 2, (y0 + y1) / 2};
      const double b0px = b0World * v.pixelsPerUnit;
      Scene sc;
      for (size_t p = 0; p < model.panels.size(); ++p) {
        if (!closed[p]) continue;
        Scene::Polygon poly;
        for (int node : model.panels[p]) poly.points.push_back(world[node]);
        poly.fill = panelColor(PanelColoring::ByShape, -1, (int)model.panels[p].size());
        poly.opacity = 0.35;
        sc.polygons.push_back(poly);
      }
      for (size_t s = 0; s < plan.struts.size(); ++s)
        if (built[s])
          sc.segments.push_back({world[plan.struts[s].from], world[plan.struts[s].to],
                                 strutColor(lat.direction(plan.struts[s].strut.direction).color),
                                 std::clamp(0.05 * b0px, 0.6, 3.0), 0.45, false});
      std::vector<char> inStep(model.nodes.size(), 0);
      for (int s : st.struts) {
        const ModelStrut& m = plan.struts[s];
        sc.segments.push_back({world[m.from], world[m.to], strutColor(lat.direction(m.strut.direction).color),
                               std::clamp(0.09 * b0px, 1.5, 5.0), 1.0, true});
        inStep[m.from] = inStep[m.to] = 1;
      }
      // Only this step's balls are drawn (numbered); balls placed earlier show as strut ends.
      for (size_t node = 0; node < model.nodes.size(); ++node)
        if (inStep[node])
          sc.discs.push_back({world[node], std::clamp(0.1 * b0px, 2.0, 6.0), ballColor(), std::to_string(plan.ballNumber[node])});
      out << renderSvg(sc, v, false);
    }
    out << "<div><h3>Step " << k + 1 << "</h3><ol>";
    for (int s : st.struts) {
      const ModelStrut& m = plan.struts[s];
      int a = plan.ballNumber[m.from], b = plan.ballNumber[m.to];
      if (a > b) std::swap(a, b);
      out << "<li><span class=\"swatch\" style=\"background:" << strutColor(lat.direction(m.strut.direction).color).hex()
          << "\"></span> " << partName(m) << ": ball " << a << " – ball " << b << "</li>";
      built[s] = 1;
    }
    out << "</ol>";
    if (!st.newBalls.empty()) {
      out << "<p>New balls:";
      for (size_t i = 0; i < st.newBalls.size(); ++i) out << (i ? ", " : " ") << plan.ballNumber[st.newBalls[i]];
      out << ".</p>";
    }
    if (!st.completedPanels.empty()) {
      out << "<p>Closes ";
      for (size_t i = 0; i < st.completedPanels.size(); ++i) {
        const int p = st.completedPanels[i];
        closed[p] = 1;
        std::vector<GVec3> corners;
        for (int node : model.panels[p]) corners.push_back(model.nodes[node]);
        out << (i ? "; " : "") << (model.panels[p].size() == 3 ? "triangle " : "quad ") << table.panelClass(table.classify(corners)).name
            << " (balls";
        for (size_t j = 0; j < model.panels[p].size(); ++j) out << (j ? ", " : " ") << plan.ballNumber[model.panels[p][j]];
        out << ")";
      }
      out << ".</p>";
    }
    out << "</div></div>\n";
  }
  out << "</div>\n</body>\n</html>\n";
  return out.str();
}

void writeBuildSheet(const ZomeModel& model, const std::string& path, const BuildSheetOptions& options) {
  writeFileAtomically(path, buildSheetHtml(model, options));
}

}  // namespace zome::io
