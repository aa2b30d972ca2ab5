// The input repairs of zome/input_repair.hpp: soup-level steps (weld, drop, orient, component),
// then mesh-level steps (cut, hole filling), then the disk check.
#include "zome/openmesh_gcc_warning.hpp"  // first: silences a GCC 12 false positive in OpenMesh
#include "zome/input_repair.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include "cut.hpp"
#include "hole_fill.hpp"
#include "union_find.hpp"
#include "zome/error.hpp"

namespace zome {

namespace {

[[noreturn]] void refuse(const std::string& file, const std::string& what) { throw InputError(file + ": " + what); }

std::string plural(size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

std::string fmt(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x;
  return s.str();
}

// Exact coordinates as a key (−0 and +0 are the same point).
std::array<double, 3> keyOf(const Eigen::Vector3d& p) { return {p.x() + 0.0, p.y() + 0.0, p.z() + 0.0}; }

double polygonArea(const std::vector<int>& face, const std::vector<Eigen::Vector3d>& pts) {
  Eigen::Vector3d newell = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < face.size(); ++k)
    newell += (pts[(size_t)face[k]] - pts[(size_t)face[0]]).cross(pts[(size_t)face[(k + 1) % face.size()]] - pts[(size_t)face[0]]);
  return 0.5 * newell.norm();
}

// The soup-level steps. `fileVertex[i]` follows file vertex i to its index in the cleaned soup (-1: dropped).
PolygonSoup repairSoup(const PolygonSoup& in, const PrepareOptions& opt, PreparedSurface& out, std::vector<long>& fileVertex) {
  const MeshReport& report = out.input;
  PolygonSoup soup;
  soup.file = in.file;
  soup.format = in.format;
  soup.encoding = in.encoding;
  std::vector<char> used(in.points.size(), 0);
  for (size_t f = 0; f < in.faces.size(); ++f)
    for (int v : in.faces[f]) {
      if (!in.points[(size_t)v].allFinite())
        refuse(in.file, "vertex " + std::to_string(v) + " has a NaN or infinite coordinate and is used by face " +
                            std::to_string(f) + " (no repair can place it)");
      used[(size_t)v] = 1;
    }

  // Weld vertices with identical coordinates (unused ones are dropped below anyway).
  std::map<std::array<double, 3>, int> firstAt;
  std::vector<int> weld(in.points.size(), -1);
  size_t welded = 0;
  for (size_t i = 0; i < in.points.size(); ++i) {
    if (!used[i]) continue;
    const auto [it, fresh] = firstAt.emplace(keyOf(in.points[i]), (int)i);
    weld[i] = it->second;
    if (!fresh) ++welded;
  }
  if (welded && opt.strict)
    refuse(in.file, plural(welded, "vertex repeats", "vertices repeat") + " the coordinates of an earlier one (strict: not welded)");
  if (welded) out.steps.push_back("welded " + plural(welded, "vertex", "vertices") + " onto earlier vertices with identical coordinates");

  // Faces: repeated consecutive corners collapse; drop what is degenerate or repeated.
  const double diagonal = report.bounds.isEmpty() ? 0.0 : report.bounds.diagonal().norm();
  const double areaTolerance = 1e-12 * diagonal * diagonal;
  std::set<std::vector<int>> seen;
  std::vector<std::vector<int>> faces;
  size_t degenerate = 0, duplicate = 0;
  long firstDegenerate = -1, firstDuplicate = -1;
  for (size_t f = 0; f < in.faces.size(); ++f) {
    std::vector<int> face;
    for (int v : in.faces[f]) {
      const int w = weld[(size_t)v];
      if (face.empty() || face.back() != w) face.push_back(w);
    }
    while (face.size() > 1 && face.front() == face.back()) face.pop_back();
    std::vector<int> sorted(face);
    std::sort(sorted.begin(), sorted.end());
    if (face.size() < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end() ||
        polygonArea(face, in.points) <= areaTolerance) {
      if (!degenerate) firstDegenerate = (long)f;
      ++degenerate;
      continue;
    }
    if (!seen.insert(sorted).second) {
      if (!duplicate) firstDuplicate = (long)f;
      ++duplicate;
      continue;
    }
    faces.push_back(face);
  }
  if (opt.strict && (degenerate || duplicate))
    refuse(in.file, degenerate ? plural(degenerate, "face is", "faces are") + " degenerate (first: face " + std::to_string(firstDegenerate) + "; strict: not dropped)"
                               : plural(duplicate, "face repeats", "faces repeat") + " an earlier face (first: face " + std::to_string(firstDuplicate) + "; strict: not dropped)");
  if (degenerate)
    out.steps.push_back("dropped " + plural(degenerate, "degenerate face", "degenerate faces") +
                        " (zero area or a repeated corner; first: face " + std::to_string(firstDegenerate) + ")");
  if (duplicate)
    out.steps.push_back("dropped " + plural(duplicate, "duplicate face", "duplicate faces") +
                        " (the vertices of an earlier face; first: face " + std::to_string(firstDuplicate) + ")");
  if (faces.empty()) refuse(in.file, "no face is left after dropping degenerate and duplicate faces");

  // Compact the used vertices (file order kept).
  std::vector<int> newIndex(in.points.size(), -1);
  for (const auto& face : faces)
    for (int v : face) newIndex[(size_t)v] = 0;
  int n = 0;
  for (size_t i = 0; i < in.points.size(); ++i)
    if (newIndex[i] == 0) {
      newIndex[i] = n++;
      soup.points.push_back(in.points[i]);
    }
  for (auto& face : faces)
    for (int& v : face) v = newIndex[(size_t)v];
  fileVertex.assign(in.points.size(), -1);
  for (size_t i = 0; i < in.points.size(); ++i)
    if (weld[i] >= 0) fileVertex[i] = newIndex[(size_t)weld[i]];
  const size_t unused = in.points.size() - (size_t)n - welded;
  if (unused && opt.strict)
    refuse(in.file, plural(unused, "vertex is", "vertices are") + " used by no face (strict: not dropped)");
  if (unused) out.steps.push_back("dropped " + plural(unused, "vertex", "vertices") + " used by no (remaining) face");

  // Orientation and non-manifold vertices/edges: CGAL orients each component and duplicates the
  // points where fans or sheets meet.
  const std::vector<std::vector<int>> before = faces;
  const size_t originalPoints = soup.points.size();
  // Measured again on what is left: a dropped duplicate face no longer makes its edge non-manifold.
  PolygonSoup left;
  left.points = soup.points;
  left.faces = faces;
  const MeshReport cleaned = inspectPolygons(left);
  const bool structural = cleaned.nonManifoldEdges || cleaned.nonManifoldVertices || cleaned.inconsistentOrientation;
  if (structural && opt.strict)
    refuse(in.file, "cannot be stored as a manifold triangle mesh: " + cleaned.diskProblem() + " (strict: not split)");
  int split = 0;
  if (structural) split = detail::orientSoup(soup.points, faces);
  std::vector<int> origin(soup.points.size());
  {
    std::map<std::array<double, 3>, int> at;
    for (size_t i = 0; i < originalPoints; ++i) {
      at.emplace(keyOf(soup.points[i]), (int)i);
      origin[i] = (int)i;
    }
    for (size_t i = originalPoints; i < soup.points.size(); ++i) origin[i] = at.at(keyOf(soup.points[i]));
  }
  // Components through shared vertices (after the split, a bow-tie's fans are apart).
  UnionFind uf(soup.points.size());
  for (const auto& face : faces)
    for (int v : face) uf.unite((size_t)face[0], (size_t)v);
  std::map<size_t, int> componentOf;
  std::vector<double> componentArea;
  std::vector<int> faceComponent(faces.size());
  for (size_t f = 0; f < faces.size(); ++f) {
    const auto [it, fresh] = componentOf.emplace(uf.find((size_t)faces[f][0]), (int)componentArea.size());
    if (fresh) componentArea.push_back(0);
    faceComponent[f] = it->second;
    componentArea[(size_t)it->second] += polygonArea(faces[f], soup.points);
  }
  // Keep each component's majority orientation of the file (CGAL may flip a whole component).
  if (structural) {
    std::vector<double> flippedArea(componentArea.size(), 0);
    std::vector<char> flipped(faces.size(), 0);
    size_t flippedFaces = 0;
    for (size_t f = 0; f < faces.size(); ++f) {
      const auto& was = before[f];
      const auto& now = faces[f];
      const auto at = std::find(was.begin(), was.end(), origin[(size_t)now[0]]) - was.begin();
      flipped[f] = was[(size_t)(at + 1) % was.size()] != origin[(size_t)now[1]];
      if (flipped[f]) flippedArea[(size_t)faceComponent[f]] += polygonArea(now, soup.points);
    }
    for (size_t f = 0; f < faces.size(); ++f) {
      if (2 * flippedArea[(size_t)faceComponent[f]] > componentArea[(size_t)faceComponent[f]]) {
        std::reverse(faces[f].begin(), faces[f].end());
        flipped[f] = !flipped[f];
      }
      flippedFaces += flipped[f];
    }
    if (cleaned.nonManifoldEdges || cleaned.nonManifoldVertices)
      out.steps.push_back(
          "split " +
          (cleaned.nonManifoldEdges ? plural(cleaned.nonManifoldEdges, "non-manifold edge", "non-manifold edges") : std::string()) +
          (cleaned.nonManifoldEdges && cleaned.nonManifoldVertices ? " and " : "") +
          (cleaned.nonManifoldVertices ? plural(cleaned.nonManifoldVertices, "non-manifold vertex", "non-manifold vertices")
                                       : std::string()) +
          " apart (" + plural((size_t)split, "vertex", "vertices") + " duplicated, CGAL orient_polygon_soup)");
    if (flippedFaces)
      out.steps.push_back("reversed " + plural(flippedFaces, "face", "faces") +
                          " to orient every component consistently (the majority's orientation is kept)");
  }

  // One component: the largest by area, or the one asked for.
  const size_t components = componentArea.size();
  if (components > 1 && opt.strict)
    refuse(in.file, std::to_string(components) + " connected components; a disk has one (strict: none dropped)");
  std::vector<int> rank(components);
  std::iota(rank.begin(), rank.end(), 0);
  std::stable_sort(rank.begin(), rank.end(), [&](int a, int b) { return componentArea[(size_t)a] > componentArea[(size_t)b]; });
  if (opt.component >= (long)components)
    throw OptionsError("component " + std::to_string(opt.component) + " is out of range: the surface has " +
                       plural(components, "component", "components") + " (0 = the largest)");
  const int keep = rank[(size_t)std::max(0L, opt.component)];
  if (components > 1) {
    double total = 0;
    for (double a : componentArea) total += a;
    out.removedArea += total - componentArea[(size_t)keep];
    out.steps.push_back((opt.component <= 0 ? std::string("kept the largest of ")
                                            : "kept component " + std::to_string(opt.component) + " (by decreasing area) of ") +
                        std::to_string(components) + " connected components (" +
                        fmt(100.0 * componentArea[(size_t)keep] / total) + "% of the area); dropped the other " +
                        std::to_string(components - 1));
  }
  // The kept faces and their vertices, numbered in the file's order.
  std::vector<int> remap(soup.points.size(), -1);
  for (size_t f = 0; f < faces.size(); ++f)
    if (faceComponent[f] == keep)
      for (int v : faces[f]) remap[(size_t)v] = 0;
  std::vector<Eigen::Vector3d> points;
  for (size_t i = 0; i < remap.size(); ++i)
    if (remap[i] == 0) {
      remap[i] = (int)points.size();
      points.push_back(soup.points[i]);
    }
  for (size_t f = 0; f < faces.size(); ++f) {
    if (faceComponent[f] != keep) continue;
    for (int& v : faces[f]) v = remap[(size_t)v];
    soup.faces.push_back(faces[f]);
  }
  soup.points = std::move(points);
  for (long& v : fileVertex)
    if (v >= 0) v = remap[(size_t)v];
  return soup;
}

// --cut auto: the lowest plane cut of the bottom (world −Y), then of the back (−Z), −X, +Y, +Z, +X,
// at 5 %, 10 %, 15 %, 20 %, 30 % of the extent, whose largest remaining component is a disk with
// at least half of the area.
bool autoCut(TriMesh& mesh, double eps, std::string& how) {
  const double total = meshArea(mesh);
  Eigen::AlignedBox3d box;
  for (auto v : mesh.vertices()) box.extend(Eigen::Vector3d(mesh.point(v)[0], mesh.point(v)[1], mesh.point(v)[2]));
  const struct {
    int axis;
    double sign;
    const char* name;
  } sides[] = {{1, -1, "bottom (-Y)"}, {2, -1, "back (-Z)"}, {0, -1, "-X side"},
               {1, 1, "top (+Y)"},     {2, 1, "front (+Z)"}, {0, 1, "+X side"}};
  for (const auto& side : sides) {
    for (double t : {0.05, 0.10, 0.15, 0.20, 0.30}) {
      const double lo = box.min()[side.axis], hi = box.max()[side.axis];
      // Keep the points farther than t·extent from the chosen side.
      const double at = side.sign < 0 ? lo + t * (hi - lo) : hi - t * (hi - lo);
      TriMesh trial = mesh;
      std::vector<double> level(trial.n_vertices());
      for (auto v : trial.vertices()) level[(size_t)v.idx()] = -side.sign * (trial.point(v)[side.axis] - at);
      detail::cutAtLevel(trial, level, eps);
      if (trial.n_faces() == 0) continue;
      detail::keepLargestComponent(trial);
      if (meshArea(trial) < 0.5 * total || !detail::diskProblemOf(trial).empty()) continue;
      const char axis = "XYZ"[side.axis];
      how = "cut off the " + std::string(side.name) + " " + fmt(100 * t) + "% of the extent (plane " + axis + " = " +
            fmt(at) + ", --cut auto)";
      mesh = std::move(trial);
      return true;
    }
  }
  return false;
}

void cutSurface(TriMesh& mesh, const std::string& file, const CutOptions& cut, long cutVertex, PreparedSurface& out) {
  const double before = meshArea(mesh);
  Eigen::AlignedBox3d box;
  for (auto v : mesh.vertices()) box.extend(Eigen::Vector3d(mesh.point(v)[0], mesh.point(v)[1], mesh.point(v)[2]));
  const double eps = 1e-9 * box.diagonal().norm();
  std::string how;
  if (cut.mode == CutOptions::Mode::Auto) {
    if (!autoCut(mesh, eps, how))
      refuse(file, "--cut auto found no plane cut (bottom, back or sides, up to 30% of the extent) that leaves a disk; "
                   "give --cut-plane or --cut-vertex");
  } else if (cut.mode == CutOptions::Mode::Plane) {
    const Eigen::Vector3d n = cut.planeNormal.normalized();
    std::vector<double> level(mesh.n_vertices());
    for (auto v : mesh.vertices()) {
      const auto p = mesh.point(v);
      level[(size_t)v.idx()] = n.dot(Eigen::Vector3d(p[0], p[1], p[2]) - cut.planePoint);
    }
    detail::cutAtLevel(mesh, level, eps);
    if (mesh.n_faces() == 0) refuse(file, "--cut-plane removes the whole surface (the normal points to the side that is kept)");
    how = "cut away the part behind the plane through (" + fmt(cut.planePoint.x()) + ", " + fmt(cut.planePoint.y()) + ", " +
          fmt(cut.planePoint.z()) + ") with normal (" + fmt(n.x()) + ", " + fmt(n.y()) + ", " + fmt(n.z()) + ")";
  } else {
    // The geodesic disk around the vertex: the smallest edge-path radius that keeps keepAreaShare
    // of the area; the rim is the interpolated circle of that radius.
    const std::vector<double> d = detail::edgeDistances(mesh, (int)cutVertex);
    std::vector<std::pair<double, double>> faces;  // (farthest corner distance, area)
    for (auto f : mesh.faces()) {
      double far = 0;
      for (auto v : mesh.fv_range(f)) far = std::max(far, d[(size_t)v.idx()]);
      auto h = mesh.halfedge_handle(f);
      const auto p0 = mesh.point(mesh.from_vertex_handle(h)), p1 = mesh.point(mesh.to_vertex_handle(h));
      const auto p2 = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)));
      faces.push_back({far, 0.5 * ((p1 - p0) % (p2 - p0)).norm()});
    }
    std::sort(faces.begin(), faces.end());
    double radius = faces.back().first, sum = 0;
    for (const auto& [far, a] : faces) {
      sum += a;
      if (sum >= cut.keepAreaShare * before) {
        radius = far;
        break;
      }
    }
    std::vector<double> level(mesh.n_vertices());
    for (size_t v = 0; v < level.size(); ++v) level[v] = std::isfinite(d[v]) ? radius - d[v] : -1.0;
    detail::cutAtLevel(mesh, level, eps);
    how = "kept the geodesic disk of radius " + fmt(radius) + " around file vertex " + std::to_string(cut.vertex) + " (" +
          fmt(100 * cut.keepAreaShare) + "% of the area)";
  }
  double dropped = 0;
  const int pieces = detail::keepLargestComponent(mesh, &dropped);
  if (pieces > 1) how += "; kept the largest of " + std::to_string(pieces) + " pieces";
  out.removedArea += before - meshArea(mesh);
  out.steps.push_back(how + " (" + fmt(100 * (before - meshArea(mesh)) / before) + "% of the area removed)");
}

}  // namespace

nlohmann::json PreparedSurface::toJson() const {
  nlohmann::json j;
  j["steps"] = steps;
  j["removed_area"] = removedArea;
  nlohmann::json hs = nlohmann::json::array();
  for (const FilledHole& h : holes)
    hs.push_back({{"edges", h.edges},
                  {"perimeter", h.perimeter},
                  {"area", h.area},
                  {"patch_faces", h.patchFaces},
                  {"faired", h.faired},
                  {"before_cut", h.beforeCut},
                  {"centre", {h.centre.x(), h.centre.y(), h.centre.z()}}});
  j["holes_filled"] = hs;
  return j;
}

PreparedSurface prepareSurface(const PolygonSoup& soupIn, const PrepareOptions& opt) {
  PreparedSurface out;
  out.input = inspectPolygons(soupIn);
  const std::string& file = soupIn.file;
  if (opt.cut.mode == CutOptions::Mode::Plane && !(opt.cut.planeNormal.allFinite() && opt.cut.planeNormal.norm() > 0 &&
                                                   opt.cut.planePoint.allFinite()))
    throw OptionsError("--cut-plane needs a finite point and a non-zero normal");
  if (opt.cut.mode == CutOptions::Mode::Vertex && (opt.cut.vertex < 0 || opt.cut.vertex >= (long)soupIn.points.size()))
    throw OptionsError("--cut-vertex " + std::to_string(opt.cut.vertex) + " is out of range (the file has " +
                       std::to_string(soupIn.points.size()) + " vertices)");
  if (!(opt.cut.keepAreaShare > 0 && opt.cut.keepAreaShare < 1))
    throw OptionsError("cut keepAreaShare must be in (0, 1)");
  if (opt.component < -1) throw OptionsError("component must be >= 0 (or -1: the largest)");

  std::vector<long> fileVertex;
  const PolygonSoup soup = repairSoup(soupIn, opt, out, fileVertex);
  out.mesh = surfaceFromPolygons(soup);
  long cutVertex = -1;
  if (opt.cut.mode == CutOptions::Mode::Vertex) {
    cutVertex = fileVertex[(size_t)opt.cut.vertex];
    if (cutVertex < 0)
      throw OptionsError("--cut-vertex " + std::to_string(opt.cut.vertex) +
                         " is not on the surface that is kept (unused, or in a dropped component)");
  }

  // Holes: every loop but the rim (the longest) is filled for growing. A cut makes its own rim,
  // so before a cut every loop is filled (the surface is closed, then opened where asked).
  auto fillHoles = [&](bool keepRim, const char* when) {
    std::vector<detail::BoundaryLoop> loops = detail::boundaryLoops(out.mesh);
    if (loops.size() <= (keepRim ? 1u : 0u)) return;
    if (!opt.fillHoles || opt.strict)
      refuse(file, std::to_string(loops.size()) + " boundary loops (holes); a disk has exactly one (hole filling is off)");
    std::stable_sort(loops.begin(), loops.end(), [](const auto& a, const auto& b) { return a.length > b.length; });
    const size_t first = out.holes.size();
    for (size_t k = keepRim ? 1 : 0; k < loops.size(); ++k) {
      out.holes.push_back(detail::fillHole(out.mesh, loops[k].start));
      out.holes.back().beforeCut = !keepRim;
    }
    out.mesh.garbage_collection();
    double perimeter = 0;
    for (size_t k = first; k < out.holes.size(); ++k) perimeter = std::max(perimeter, out.holes[k].perimeter);
    out.steps.push_back("filled " + plural(out.holes.size() - first, "hole", "holes") + " " + when +
                        " (CGAL triangulate_refine_and_fair_hole; largest perimeter " + fmt(perimeter) +
                        (keepRim ? "; the longest loop, " + fmt(loops[0].length) + " long, stays the rim)" : ")"));
  };
  if (opt.cut.mode != CutOptions::Mode::None) {
    fillHoles(false, "before the cut");
    cutSurface(out.mesh, file, opt.cut, cutVertex, out);
    for (FilledHole& h : out.holes) h.patch.clear();  // the cut renumbered the faces
  } else if (detail::boundaryLoops(out.mesh).empty()) {
    refuse(file, "closed surface (no boundary); a Zome model grows over a disk: open it with --cut auto, "
                 "--cut-plane PX,PY,PZ,NX,NY,NZ or --cut-vertex I");
  }
  fillHoles(true, "inside the rim for growing");

  const std::string problem = detail::diskProblemOf(out.mesh);
  if (!problem.empty()) {
    if (out.steps.empty()) refuse(file, "not a usable disk: " + problem);
    refuse(file, "not a usable disk after the repairs (" + out.steps.back() + "): " + problem +
                     (problem.find("Euler") != std::string::npos ? " (the surface has handles: cut them with --cut-plane)" : ""));
  }
  out.mesh.update_normals();
  return out;
}

}  // namespace zome
