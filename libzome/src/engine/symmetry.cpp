// Symmetry mode, the exact side: which Zome planes are lattice mirrors, the aligned orientation,
// and the merge of a half model with its mirror image (docs/symmetry.md).
#include "zome/angles.hpp"
#include "zome/symmetry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include <Eigen/Geometry>

#include "zome/error.hpp"
#include "zome/lattice.hpp"
#include "zome/panels.hpp"
#include "zome/planes.hpp"

namespace zome {

bool reflectionPreservesSlots(const GVec3& n) {
  if (n.isZero()) return false;
  const Lattice& L = Lattice::instance();
  const Golden nn = norm2(n);
  // (n·n)·R(v) = (n·n)·v − 2 (v·n)·n stays in Z[φ]³; compare it with (n·n)·d for each slot d.
  std::unordered_set<GVec3> scaled;
  for (const Direction& d : L.directions()) scaled.insert(nn * d.vector0);
  for (const Direction& d : L.directions()) {
    const GVec3 r = nn * d.vector0 - Golden::integer(2) * dot(d.vector0, n) * n;
    if (!scaled.count(r)) return false;
  }
  return true;
}

std::string mirrorPlaneTypeProblem(int planeType) {
  if (planeType < 1 || planeType > 6) return "there is no Zome plane type " + std::to_string(planeType) + " (1..6)";
  const Lattice& L = Lattice::instance();
  for (const Plane& p : PlaneSet::instance().planes()) {
    if (p.type != planeType) continue;
    if (reflectionPreservesSlots(p.normal)) return "";
    // Name a slot the reflection sends off the system.
    const Golden nn = norm2(p.normal);
    for (const Direction& d : L.directions()) {
      const GVec3 r = nn * d.vector0 - Golden::integer(2) * dot(d.vector0, p.normal) * p.normal;
      bool found = false;
      for (const Direction& e : L.directions()) found = found || nn * e.vector0 == r;
      if (found) continue;
      const char* axis = planeType == 2 ? "red" : planeType == 3 ? "yellow" : "no";
      std::ostringstream s;
      s << "a mirror across a Zome plane of type " << planeType << " (normal along " << axis
        << " axis) is no symmetry of the Zome system: it maps the " << colorName(d.color)
        << " slot direction " << d.index << " to a direction no node has, so the mirrored half could not be "
        << "built with the same node orientation; use --symmetry-plane-type 1";
      return s.str();
    }
  }
  return "";  // not reached: a type whose reflections keep every slot is a mirror of the system
}

Eigen::Matrix3d mirrorAlignedRotation(const Eigen::Vector3d& normal, double angle) {
  const Eigen::Vector3d n = normal.normalized();
  const Eigen::Vector3d y = n.unitOrthogonal();
  Eigen::Matrix3d A;
  A.col(0) = n;
  A.col(1) = y;
  A.col(2) = n.cross(y);
  return A * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

const std::vector<int>& mirrorPlaneDirections() {
  static const std::vector<int> ids = [] {
    std::vector<int> out;
    for (const Direction& d : Lattice::instance().directions())
      if (onMirror(d.vector0)) out.push_back(d.index);
    return out;
  }();
  return ids;
}

void SymmetryOptions::validate() const {
  if (!enabled) return;
  if (planeType < 1 || planeType > 3)
    throw OptionsError("symmetry plane type = " + std::to_string(planeType) + " is out of range (1, 2 or 3)");
  if (!(std::isfinite(maxResidual) && maxResidual > 0 && maxResidual <= 1))
    throw OptionsError("symmetry maxResidual = " + std::to_string(maxResidual) + " is out of range (0, 1]");
  if (plane) {
    if (!plane->point.allFinite() || !plane->normal.allFinite())
      throw OptionsError("the symmetry plane is not finite (point and normal must be finite numbers)");
    if (!(plane->normal.norm() > 1e-12)) throw OptionsError("the symmetry plane's normal is the zero vector");
  }
}

std::vector<double> sectionAlignedAngles(const PlaneSection& section, const Eigen::Vector3d& normal, int count) {
  // In-plane slot directions of x = 0 as angles in the (y, z) plane.
  std::vector<double> slots;
  for (const Direction& d : Lattice::instance().directions())
    if (d.vector0.x.isZero()) slots.push_back(std::atan2(d.unit.z(), d.unit.y()));
  const Eigen::Matrix3d A = mirrorAlignedRotation(normal, 0.0);
  std::vector<std::pair<double, double>> dirs;  // (angle in the plane, length)
  for (const auto& s : section.segments) {
    const Eigen::Vector3d w = A.transpose() * (s.second - s.first);
    const double l = std::hypot(w.y(), w.z());
    if (l > 0) dirs.emplace_back(std::atan2(w.z(), w.y()), l);
  }
  const int steps = 720;  // quarter-degree grid over [0, π): the slot set is symmetric under a half turn
  std::vector<double> misfit(steps, 0.0);
  for (int i = 0; i < steps; ++i) {
    const double a = kPi * i / steps;
    double sum = 0;
    for (const auto& w : dirs) {
      double m = 1;
      for (double u : slots) m = std::min(m, std::pow(std::sin(w.first - u - a), 2));
      sum += w.second * m;
    }
    misfit[i] = sum;
  }
  std::vector<int> minima;
  for (int i = 0; i < steps; ++i)
    if (misfit[i] <= misfit[(i + steps - 1) % steps] && misfit[i] < misfit[(i + 1) % steps]) minima.push_back(i);
  if (minima.empty()) minima.push_back(0);
  std::stable_sort(minima.begin(), minima.end(), [&](int a, int b) { return misfit[a] < misfit[b]; });
  std::vector<double> out;
  for (int i : minima) {
    if ((int)out.size() >= count) break;
    out.push_back(kPi * i / steps);
  }
  return out;
}

ZomeModel mirrorHalfModel(const ZomeModel& half, const std::vector<int>& acrossPlane) {
  ZomeModel out;
  out.transform = half.transform;
  out.extra = half.extra;
  out.nodes = half.nodes;
  std::vector<int> image(half.nodes.size(), -1);
  for (size_t i = 0; i < half.nodes.size(); ++i) {
    const int side = mirrorSide(half.nodes[i]);
    if (side < 0) throw Error("internal error: a node of the half model lies on the wrong side of the mirror plane");
    if (side == 0) {
      image[i] = (int)i;
    } else {
      image[i] = (int)out.nodes.size();
      out.nodes.push_back(mirrored(half.nodes[i]));
    }
  }
  out.panels = half.panels;
  std::vector<char> merged(half.panels.size(), 0);
  for (int p : acrossPlane) {
    // Triangle (a, b, c) with a, b on the plane and its image (c', b, a): the quad (a, c', b, c).
    const std::vector<int>& t = half.panels.at((size_t)p);
    if (t.size() != 3) throw Error("internal error: only a triangle merges with its mirror image");
    for (int i = 0; i < 3; ++i) {
      const int a = t[i], b = t[(i + 1) % 3], c = t[(i + 2) % 3];
      if (mirrorSide(half.nodes[a]) == 0 && mirrorSide(half.nodes[b]) == 0 && mirrorSide(half.nodes[c]) > 0) {
        out.panels[(size_t)p] = {a, image[c], b, c};
        merged[(size_t)p] = 1;
      }
    }
    if (!merged[(size_t)p]) throw Error("internal error: a triangle merged across the plane has no edge on it");
  }
  for (size_t k = 0; k < half.panels.size(); ++k) {
    if (merged[k]) continue;
    const auto& p = half.panels[k];
    std::vector<int> q;
    for (auto it = p.rbegin(); it != p.rend(); ++it) q.push_back(image[*it]);  // reversed: a mirror flips orientation
    out.panels.push_back(q);
  }
  if (half.extra.contains("panel_classes")) {
    nlohmann::json classes = nlohmann::json::array();
    const PanelTable& T = PanelTable::instance();
    for (const auto& p : out.panels) {
      std::vector<GVec3> c;
      for (int v : p) c.push_back(out.nodes[v]);
      classes.push_back(T.classify(c));
    }
    out.extra["panel_classes"] = classes;
  }
  return out;
}

bool nodeSetIsMirrorSymmetric(const ZomeModel& model) {
  std::unordered_set<GVec3> nodes(model.nodes.begin(), model.nodes.end());
  for (const GVec3& p : model.nodes)
    if (!nodes.count(mirrored(p))) return false;
  return true;
}

std::vector<std::pair<int, int>> mirrorChainEdges(const ZomeModel& model) {
  std::vector<std::pair<int, int>> edges;
  for (const std::vector<int>& panel : model.panels)
    for (size_t k = 0; k < panel.size(); ++k) {
      const int a = panel[k], b = panel[(k + 1) % panel.size()];
      if (onMirror(model.nodes[a]) && onMirror(model.nodes[b])) edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

bool sameSymmetryRequest(const SymmetryOptions& a, const SymmetryOptions& b) {
  if (a.enabled != b.enabled) return false;
  if (!a.enabled) return true;
  if (a.planeType != b.planeType || a.maxResidual != b.maxResidual || a.plane.has_value() != b.plane.has_value())
    return false;
  return !a.plane || (a.plane->point == b.plane->point && a.plane->normal == b.plane->normal);
}

}  // namespace zome

namespace zome {

namespace {
std::string formatPlane(const SymmetryPlane& p) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "point (%g, %g, %g), normal (%g, %g, %g)", p.point.x(), p.point.y(), p.point.z(),
                p.normal.x(), p.normal.y(), p.normal.z());
  return buf;
}
}  // namespace

std::string symmetryPlaneProblem(const TriMesh& mesh, const SymmetryPlane& plane) {
  if (!planeSection(mesh, plane).empty()) return "";
  return "the symmetry plane (" + formatPlane(plane) + ") misses the surface: it crosses no triangle";
}

SymmetrySetup prepareSymmetry(const TriMesh& input, const SurfaceQuery& surface, const SymmetryOptions& options,
                              const Eigen::Vector3d& start, int tries) {
  options.validate();
  const std::string problem = mirrorPlaneTypeProblem(options.planeType);
  if (!problem.empty()) throw OptionsError(problem);
  SymmetrySetup s;
  s.planeType = options.planeType;
  if (options.plane) {
    s.plane = *options.plane;
    s.plane.normal.normalize();
  } else {
    const SymmetryFit fit = fitSymmetryPlane(input, surface);
    s.plane = fit.plane;
    s.fitted = true;
  }
  s.section = planeSection(input, s.plane);
  if (s.section.empty()) throw InputError(symmetryPlaneProblem(input, s.plane));
  s.residual = symmetryResidual(input, surface, s.plane);
  if (!(s.residual <= options.maxResidual)) {
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "the surface is not mirror symmetric enough about the %s plane (%s): residual %.3g %% of the "
                  "bounding-box diagonal, at most %.3g %% allowed",
                  s.fitted ? "best fitted" : "given", formatPlane(s.plane).c_str(), 100.0 * s.residual,
                  100.0 * options.maxResidual);
    throw InputError(buf);
  }
  s.start = s.section.closestPoint(start);
  s.angles = sectionAlignedAngles(s.section, s.plane.normal, std::max(1, tries));
  return s;
}

Eigen::Matrix3d SymmetrySetup::rotation(int k) const {
  const int n = (int)angles.size();
  const double a = k < n ? angles[k] : angles.front() + 0.05 * (k - n + 1);
  return mirrorAlignedRotation(plane.normal, a);
}

nlohmann::json SymmetrySetup::report(const ZomeModel& model, double b0World) const {
  int chain = 0;
  double sum = 0, worst = 0;
  for (const GVec3& p : model.nodes) {
    if (!onMirror(p)) continue;
    const double d = section.distance(model.transform.apply(p)) / b0World;
    ++chain;
    sum += d;
    worst = std::max(worst, d);
  }
  // The angle of the chosen rotation about the normal (the model's transform).
  const Eigen::Matrix3d A = mirrorAlignedRotation(plane.normal, 0.0);
  const Eigen::Matrix3d turn = A.transpose() * model.transform.rotation;
  const double angle = std::atan2(turn(2, 1), turn(1, 1));
  return {{"plane", {{"point", {plane.point.x(), plane.point.y(), plane.point.z()}},
                     {"normal", {plane.normal.x(), plane.normal.y(), plane.normal.z()}}}},
          {"fitted", fitted},
          {"planeType", planeType},
          {"residual", residual},
          {"residualUnit", "RMS distance of the mirrored surface to the surface / bounding-box diagonal"},
          {"sectionLength", section.length()},
          {"inPlaneAngleDeg", angle * kRadToDeg},
          {"chainNodes", chain},
          {"chainDistanceMean", chain > 0 ? sum / chain : 0.0},
          {"chainDistanceMax", worst},
          {"chainDistanceUnit", "b0"},
          {"exactlySymmetric", nodeSetIsMirrorSymmetric(model)}};
}

}  // namespace zome
