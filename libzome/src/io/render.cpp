#include "zome/io/render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <Eigen/Geometry>

#include "zome/error.hpp"
#include "zome/io/bom.hpp"
#include "zome/lattice.hpp"
#include "zome/panels.hpp"

namespace zome::io {

void RenderOptions::validate() const {
  if (width < 16 || width > 8192) throw OptionsError("RenderOptions.width = " + std::to_string(width) + " is outside 16..8192");
  if (height < 16 || height > 8192)
    throw OptionsError("RenderOptions.height = " + std::to_string(height) + " is outside 16..8192");
  if (!(margin >= 0 && margin <= 0.45))
    throw OptionsError("RenderOptions.margin = " + std::to_string(margin) + " is outside [0, 0.45]");
}

Eigen::Vector3d View::project(const Eigen::Vector3d& p) const {
  const double x = (p.dot(right) - centre.x()) * pixelsPerUnit + width / 2.0;
  const double y = height / 2.0 - (p.dot(up) - centre.y()) * pixelsPerUnit;
  return {x, y, p.dot(toViewer)};
}

View modelOrientation(const ZomeModel& model) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (const auto& panel : model.panels) {
    if (panel.size() < 3) continue;
    for (size_t i = 1; i + 1 < panel.size(); ++i) {
      if (panel[0] < 0 || panel[i + 1] >= (int)model.nodes.size() || panel[i] >= (int)model.nodes.size()) continue;
      const Eigen::Vector3d a = model.worldPosition(panel[0]), b = model.worldPosition(panel[i]),
                            c = model.worldPosition(panel[i + 1]);
      n += (b - a).cross(c - a);
    }
  }
  if (n.norm() < 1e-12) n = Eigen::Vector3d(0, 0, 1);
  n.normalize();
  Eigen::Vector3d worldUp(0, 1, 0);
  if (std::fabs(n.dot(worldUp)) > 0.95) worldUp = Eigen::Vector3d(0, 0, 1);
  Eigen::Vector3d up = (worldUp - n * n.dot(worldUp)).normalized();
  Eigen::Vector3d right = up.cross(n).normalized();
  // Tilt: look a little from above and from the right so that the relief shows.
  Eigen::Vector3d toViewer = (n + 0.35 * up + 0.25 * right).normalized();
  up = (up - toViewer * toViewer.dot(up)).normalized();
  right = up.cross(toViewer).normalized();
  View v;
  v.right = right;
  v.up = up;
  v.toViewer = toViewer;
  return v;
}

View fitView(View v, const std::vector<Eigen::Vector3d>& points, int width, int height, double margin) {
  v.width = width;
  v.height = height;
  if (points.empty()) return v;
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const auto& p : points) {
    const double x = p.dot(v.right), y = p.dot(v.up);
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  const double w = std::max(x1 - x0, 1e-9), h = std::max(y1 - y0, 1e-9);
  const double usable = 1.0 - 2.0 * margin;
  v.pixelsPerUnit = std::min(width * usable / w, height * usable / h);
  v.centre = {(x0 + x1) / 2, (y0 + y1) / 2};
  return v;
}

Scene modelScene(const ZomeModel& model, const RenderOptions& options, const View& view) {
  Scene scene;
  const Lattice& lat = Lattice::instance();
  const double b0px = Lattice::b0Length() * model.transform.scale * view.pixelsPerUnit;
  if (options.panels) {
    const PanelTable& table = PanelTable::instance();
    for (const auto& panel : model.panels) {
      Scene::Polygon poly;
      std::vector<GVec3> corners;
      for (int v : panel) {
        poly.points.push_back(model.worldPosition(v));
        corners.push_back(model.nodes[v]);
      }
      const int cls = options.coloring == PanelColoring::ByClass ? table.classify(corners) : -1;
      poly.fill = panelColor(options.coloring, cls, (int)panel.size());
      scene.polygons.push_back(std::move(poly));
    }
  }
  if (options.struts) {
    const double w = std::clamp(0.06 * b0px, 0.4, 4.0);
    for (const ModelStrut& s : modelStruts(model))
      scene.segments.push_back({model.worldPosition(s.from), model.worldPosition(s.to),
                                strutColor(lat.direction(s.strut.direction).color), w, 1.0, false});
  }
  if (options.balls) {
    const double r = std::clamp(0.09 * b0px, 0.5, 5.0);
    for (size_t i = 0; i < model.nodes.size(); ++i) scene.discs.push_back({model.worldPosition((int)i), r, ballColor(), ""});
  }
  return scene;
}

namespace {

std::string f1(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

Rgb shadeColor(Rgb c, double k) {
  auto s = [k](uint8_t x) { return (uint8_t)std::lround(std::clamp(x * k, 0.0, 255.0)); };
  return {s(c.r), s(c.g), s(c.b)};
}


}  // namespace

std::string escapeXml(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

std::string renderSvg(const Scene& scene, const View& view, bool xmlHeader) {
  struct Item {
    double depth;
    int kind;  // 0 polygon, 1 segment, 2 disc
    size_t index;
  };
  std::vector<Item> items;
  const double W = view.width, H = view.height;
  auto visible = [&](const std::vector<Eigen::Vector3d>& pts, double pad) {
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (const auto& p : pts) x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
    return x1 >= -pad && x0 <= W + pad && y1 >= -pad && y0 <= H + pad;
  };
  // Depth keys: panels by their mean depth; a strut lies on the edge of the panels it bounds, so
  // it takes its nearer end's depth (drawn over the panels behind that edge); a ball sits at a
  // corner, so it goes just in front of its centre depth.
  const double bias = 1e-9;
  std::vector<std::vector<Eigen::Vector3d>> projPoly(scene.polygons.size());
  for (size_t i = 0; i < scene.polygons.size(); ++i) {
    double d = 0;
    for (const auto& p : scene.polygons[i].points) {
      projPoly[i].push_back(view.project(p));
      d += projPoly[i].back().z();
    }
    if (projPoly[i].size() < 3 || !visible(projPoly[i], 0)) continue;
    items.push_back({d / projPoly[i].size(), 0, i});
  }
  for (size_t i = 0; i < scene.segments.size(); ++i) {
    const Eigen::Vector3d a = view.project(scene.segments[i].a), b = view.project(scene.segments[i].b);
    if (!visible({a, b}, scene.segments[i].width)) continue;
    items.push_back({std::max(a.z(), b.z()) + bias, 1, i});
  }
  for (size_t i = 0; i < scene.discs.size(); ++i) {
    const Eigen::Vector3d c = view.project(scene.discs[i].centre);
    if (!visible({c}, scene.discs[i].radius + 40)) continue;
    items.push_back({c.z() + 2 * bias, 2, i});
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    if (a.depth != b.depth) return a.depth < b.depth;
    return a.kind < b.kind;
  });
  const Eigen::Vector3d light = (view.toViewer + 0.6 * view.up - 0.4 * view.right).normalized();

  std::ostringstream out;
  if (xmlHeader) out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " << view.width << " " << view.height << "\" width=\""
      << view.width << "\" height=\"" << view.height << "\">\n";
  out << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  for (const Item& it : items) {
    if (it.kind == 0) {
      const Scene::Polygon& poly = scene.polygons[it.index];
      Rgb fill = poly.fill;
      if (poly.shade) {
        Eigen::Vector3d n = Eigen::Vector3d::Zero();
        for (size_t i = 1; i + 1 < poly.points.size(); ++i)
          n += (poly.points[i] - poly.points[0]).cross(poly.points[i + 1] - poly.points[0]);
        const double k = n.norm() > 0 ? std::fabs(n.normalized().dot(light)) : 1.0;
        fill = shadeColor(fill, 0.45 + 0.6 * k);
      }
      out << "<polygon points=\"";
      for (size_t i = 0; i < projPoly[it.index].size(); ++i)
        out << (i ? " " : "") << f1(projPoly[it.index][i].x()) << "," << f1(projPoly[it.index][i].y());
      out << "\" fill=\"" << fill.hex() << "\" stroke=\"" << shadeColor(fill, 0.8).hex() << "\" stroke-width=\"0.4\"";
      if (poly.opacity < 1) out << " fill-opacity=\"" << f1(poly.opacity) << "\" stroke-opacity=\"" << f1(poly.opacity) << "\"";
      out << "/>\n";
    } else if (it.kind == 1) {
      const Scene::Segment& s = scene.segments[it.index];
      const Eigen::Vector3d a = view.project(s.a), b = view.project(s.b);
      const std::string coords = "x1=\"" + f1(a.x()) + "\" y1=\"" + f1(a.y()) + "\" x2=\"" + f1(b.x()) + "\" y2=\"" + f1(b.y()) + "\"";
      if (s.outline)
        out << "<line " << coords << " stroke=\"#202020\" stroke-width=\"" << f1(s.width + 2.0) << "\" stroke-linecap=\"round\"/>\n";
      out << "<line " << coords << " stroke=\"" << s.color.hex() << "\" stroke-width=\"" << f1(s.width) << "\" stroke-linecap=\"round\"";
      if (s.opacity < 1) out << " stroke-opacity=\"" << f1(s.opacity) << "\"";
      out << "/>\n";
    } else {
      const Scene::Disc& d = scene.discs[it.index];
      const Eigen::Vector3d c = view.project(d.centre);
      out << "<circle cx=\"" << f1(c.x()) << "\" cy=\"" << f1(c.y()) << "\" r=\"" << f1(d.radius) << "\" fill=\"" << d.fill.hex()
          << "\" stroke=\"#606060\" stroke-width=\"0.4\"/>\n";
      if (!d.label.empty())
        out << "<text x=\"" << f1(c.x() + d.radius + 1) << "\" y=\"" << f1(c.y() - d.radius - 1)
            << "\" font-family=\"sans-serif\" font-size=\"11\" fill=\"#000000\" stroke=\"#ffffff\" stroke-width=\"2.5\" "
               "paint-order=\"stroke\">"
            << escapeXml(d.label) << "</text>\n";
    }
  }
  out << "</svg>\n";
  return out.str();
}

std::string renderModelSvg(const ZomeModel& model, const RenderOptions& options) {
  options.validate();
  requireExportable(model);
  std::vector<Eigen::Vector3d> pts;
  for (size_t i = 0; i < model.nodes.size(); ++i) pts.push_back(model.worldPosition((int)i));
  const View view = fitView(modelOrientation(model), pts, options.width, options.height, options.margin);
  return renderSvg(modelScene(model, options, view), view, true);
}

}  // namespace zome::io
