#include "DrawData.hh"

#include <cmath>

#include <Eigen/Geometry>

#include "studio/common/SurfaceObject.hh"
#include "studio/common/ZomeModelObject.hh"
#include "zome/error.hpp"
#include "zome/io/bom.hpp"
#include "zome/io/palette.hpp"
#include "zome/io/struts_export.hpp"
#include "zome/lattice.hpp"

namespace studio::draw {

namespace {

constexpr double kPhi = 1.6180339887498948482;
constexpr double kPi = 3.14159265358979323846;

Rgba rgba(const zome::io::Rgb& c, float alpha = 1.f) {
  return {float(c.rf()), float(c.gf()), float(c.bf()), alpha};
}

void push3(std::vector<float>& v, const Eigen::Vector3d& p) {
  v.push_back(float(p.x()));
  v.push_back(float(p.y()));
  v.push_back(float(p.z()));
}

void push4(std::vector<float>& v, const Rgba& c) { v.insert(v.end(), c.begin(), c.end()); }
void push4(std::vector<float>& v, const studio::Rgba& c) { v.insert(v.end(), {c.r, c.g, c.b, c.a}); }

// Area of a planar polygon given by its corners in order.
double polygonArea(const std::vector<Eigen::Vector3d>& p) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (size_t i = 1; i + 1 < p.size(); ++i) sum += (p[i] - p[0]).cross(p[i + 1] - p[0]);
  return 0.5 * sum.norm();
}

// Radius (lattice units) of the cylinder that stands for a strut of colour c: the same
// cross-section area as the prism of zome::io::writeStrutsObj (the ball's hole shrunk to
// StrutSolidOptions::crossSection; a blue hole is a square on the ball but the blue strut is a
// golden rectangle, 1/φ of the square's area).
double strutRadius(zome::Color c) {
  const zome::io::BallPolyhedron& ball = zome::io::ballPolyhedron();
  const zome::Lattice& lat = zome::Lattice::instance();
  const double shrink = zome::io::StrutSolidOptions{}.crossSection;
  for (size_t f = 0; f < ball.faces.size(); ++f) {
    if (lat.direction(ball.faceDirection[f]).color != c) continue;
    std::vector<Eigen::Vector3d> hole;
    for (int v : ball.faces[f]) hole.push_back(ball.vertices[v]);
    double area = polygonArea(hole) * shrink * shrink;
    if (c == zome::Color::Blue) area /= kPhi;
    return std::sqrt(area / kPi);
  }
  return 0.1;
}

Instance instance(const Eigen::Vector3d& c0, const Eigen::Vector3d& c1, const Eigen::Vector3d& c2,
                  const Eigen::Vector3d& origin, const Rgba& color) {
  Instance in;
  const Eigen::Vector3d cols[4] = {c0, c1, c2, origin};
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 3; ++i) in.matrix[4 * j + i] = float(cols[j][i]);
    in.matrix[4 * j + 3] = j == 3 ? 1.f : 0.f;
  }
  in.color = color;
  return in;
}

}  // namespace

Rgba defaultSurfaceColor() { return {0.62f, 0.77f, 0.60f, 1.f}; }
float panelAlpha() { return 0.45f; }

SurfaceData surfaceData(const zome::TriMesh& mesh, const std::vector<studio::Rgba>& vertexColors, bool wireframe) {
  SurfaceData s;
  s.wireframe = wireframe;
  const size_t nv = mesh.n_vertices();
  s.positions.reserve(3 * nv);
  s.normals.reserve(3 * nv);
  for (size_t i = 0; i < nv; ++i) {
    const auto vh = mesh.vertex_handle(int(i));
    const auto& p = mesh.point(vh);
    for (int k = 0; k < 3; ++k) s.positions.push_back(float(p[k]));
    const auto n = mesh.calc_vertex_normal(vh);  // area-weighted face normals, OpenMesh's own
    for (int k = 0; k < 3; ++k) s.normals.push_back(float(n[k]));
  }
  if (vertexColors.size() == nv)
    for (const studio::Rgba& c : vertexColors) push4(s.colors, c);
  for (const auto fh : mesh.faces()) {
    if (mesh.status(fh).deleted()) continue;
    for (const auto vh : mesh.fv_range(fh)) s.triangles.push_back(uint32_t(vh.idx()));
    s.faceOfTriangle.push_back(fh.idx());
  }
  for (const auto eh : mesh.edges()) {
    if (mesh.status(eh).deleted()) continue;
    const auto he = mesh.halfedge_handle(eh, 0);
    s.edges.push_back(uint32_t(mesh.from_vertex_handle(he).idx()));
    s.edges.push_back(uint32_t(mesh.to_vertex_handle(he).idx()));
  }
  return s;
}

ModelData modelData(const zome::ZomeModel& model, const std::map<int, studio::Rgba>& panelHighlight) {
  ModelData m;
  const zome::Transform& T = model.transform;
  const Eigen::Matrix3d frame = T.scale * T.rotation;  // lattice → world, linear part
  const Rgba ball = rgba(zome::io::ballColor());
  m.balls.reserve(model.nodes.size());
  for (size_t i = 0; i < model.nodes.size(); ++i)
    m.balls.push_back(instance(frame.col(0), frame.col(1), frame.col(2), model.worldPosition(int(i)), ball));

  const zome::Lattice& lat = zome::Lattice::instance();
  const double radius[3] = {strutRadius(zome::Color::Blue), strutRadius(zome::Color::Yellow),
                            strutRadius(zome::Color::Red)};
  std::vector<zome::io::ModelStrut> struts;
  std::string strutError;
  try {
    struts = zome::io::modelStruts(model);
  } catch (const zome::Error& e) {
    strutError = e.what();  // a model under repair may have a non-strut edge: draw the rest
  }
  m.struts.reserve(struts.size());
  for (const zome::io::ModelStrut& s : struts) {
    const zome::Color c = lat.direction(s.strut.direction).color;
    const Eigen::Vector3d a = model.worldPosition(s.from), b = model.worldPosition(s.to);
    const Eigen::Vector3d axis = (b - a).normalized();
    const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
    const double r = T.scale * radius[int(c)];
    m.struts.push_back(instance(u * r, v * r, b - a, a, rgba(zome::io::strutColor(c))));
  }

  const int nodes = int(model.nodes.size());
  for (size_t p = 0; p < model.panels.size(); ++p) {
    const std::vector<int>& corners = model.panels[p];
    bool inRange = corners.size() >= 3;
    for (int n : corners) inRange = inRange && n >= 0 && n < nodes;
    if (!inRange) continue;
    Rgba color = rgba(zome::io::panelColor(zome::io::PanelColoring::ByShape, -1, int(corners.size())), panelAlpha());
    const auto highlight = panelHighlight.find(int(p));
    if (highlight != panelHighlight.end()) {
      const studio::Rgba& h = highlight->second;
      color = {h.r, h.g, h.b, h.a};
    }
    std::vector<Eigen::Vector3d> w;
    for (int n : corners) w.push_back(model.worldPosition(n));
    const Eigen::Vector3d normal = (w[1] - w[0]).cross(w[2] - w[0]).normalized();
    for (size_t k = 1; k + 1 < w.size(); ++k)
      for (size_t corner : {size_t(0), k, k + 1}) {
        push3(m.panelVertices, w[corner]);
        push3(m.panelVertices, normal);
        push4(m.panelVertices, color);
        m.panelOfVertex.push_back(uint32_t(p));
      }
  }
  if (!strutError.empty()) throw StrutsMissing{std::move(m), strutError};
  return m;
}

Mesh ballMesh() {
  const zome::io::BallPolyhedron& ball = zome::io::ballPolyhedron();
  Mesh mesh;
  for (size_t f = 0; f < ball.faces.size(); ++f) {
    const std::vector<int>& face = ball.faces[f];
    const Eigen::Vector3d n = zome::Lattice::instance().direction(ball.faceDirection[f]).unit;
    const uint32_t first = uint32_t(mesh.vertices.size() / 6);
    for (int v : face) {
      push3(mesh.vertices, ball.vertices[v]);
      push3(mesh.vertices, n);
    }
    for (size_t k = 1; k + 1 < face.size(); ++k) {
      mesh.indices.push_back(first);
      mesh.indices.push_back(first + uint32_t(k));
      mesh.indices.push_back(first + uint32_t(k + 1));
    }
  }
  return mesh;
}

Mesh coarseBallMesh() {
  const zome::Lattice& lat = zome::Lattice::instance();
  std::vector<Eigen::Vector3d> red;
  for (const zome::Direction& d : lat.directions())
    if (d.color == zome::Color::Red) red.push_back(d.unit);
  Mesh mesh;
  for (const zome::Direction& d : lat.directions()) {
    if (d.color != zome::Color::Yellow) continue;
    // The face around a three-fold axis: the three red axes nearest it, counter-clockwise seen from outside.
    std::vector<Eigen::Vector3d> corners;
    for (const Eigen::Vector3d& r : red)
      if (r.dot(d.unit) > 0.79) corners.push_back(r);  // icosahedron: cos(vertex–face-centre angle) = 0.7947
    if (corners.size() != 3) continue;
    if ((corners[1] - corners[0]).cross(corners[2] - corners[0]).dot(d.unit) < 0) std::swap(corners[1], corners[2]);
    const uint32_t first = uint32_t(mesh.vertices.size() / 6);
    for (const Eigen::Vector3d& v : corners) {
      push3(mesh.vertices, 1.2 * v);
      push3(mesh.vertices, d.unit);
    }
    mesh.indices.insert(mesh.indices.end(), {first, first + 1, first + 2});
  }
  return mesh;
}

size_t appendMesh(Mesh& a, const Mesh& b) {
  const uint32_t base = uint32_t(a.vertices.size() / 6);
  const size_t offset = a.indices.size();
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (uint32_t i : b.indices) a.indices.push_back(base + i);
  return offset;
}

Mesh cylinderMesh(int sides) {
  Mesh mesh;
  for (int i = 0; i < sides; ++i) {
    const double t = 2 * kPi * i / sides;
    const Eigen::Vector3d n(std::cos(t), std::sin(t), 0);
    for (double z : {0.0, 1.0}) {
      push3(mesh.vertices, Eigen::Vector3d(n.x(), n.y(), z));
      push3(mesh.vertices, n);
    }
  }
  for (int i = 0; i < sides; ++i) {
    const uint32_t a = uint32_t(2 * i), b = uint32_t(2 * ((i + 1) % sides));
    mesh.indices.insert(mesh.indices.end(), {a, b, b + 1, a, b + 1, a + 1});
  }
  return mesh;
}

void appendOverlay(const Overlay& overlay, OverlayData& out) {
  if (!overlay.visible) return;
  for (const Overlay::Point& p : overlay.points) {
    push3(out.points, p.position);
    push4(out.points, p.color);
    out.points.push_back(p.size);
  }
  // Two triangles per segment: (end, side) of each corner.
  static const float quad[6][2] = {{0, -1}, {0, 1}, {1, 1}, {0, -1}, {1, 1}, {1, -1}};
  for (const Overlay::Segment& s : overlay.segments)
    for (const auto& corner : quad) {
      push3(out.lines, s.from);
      push3(out.lines, s.to);
      push4(out.lines, s.color);
      out.lines.insert(out.lines.end(), {s.width, corner[0], corner[1]});
    }
  for (const Overlay::Polygon& poly : overlay.polygons)
    for (size_t k = 1; k + 1 < poly.corners.size(); ++k)
      for (size_t corner : {size_t(0), k, k + 1}) {
        push3(out.triangles, poly.corners[corner]);
        push4(out.triangles, poly.color);
      }
}

ObjectData objectData(const BaseObject& object, uint64_t generation, std::string* warning) {
  ObjectData d;
  d.id = object.id();
  d.generation = generation;
  if (const auto* s = dynamic_cast<const SurfaceObject*>(&object)) {
    d.kind = ObjectData::Kind::Surface;
    d.surface = surfaceData(s->mesh, s->vertexColors, s->wireframe);
  } else if (const auto* m = dynamic_cast<const ZomeModelObject*>(&object)) {
    d.kind = ObjectData::Kind::Model;
    try {
      d.model = modelData(m->model, m->panelHighlight);
    } catch (StrutsMissing& partial) {
      d.model = std::move(partial.data);
      if (warning) *warning = "model " + std::to_string(object.id()) + " drawn without struts: " + partial.reason;
    }
  }
  for (const auto& named : object.overlays) appendOverlay(named.second, d.overlay);
  d.bounds = boundsOf(d);
  return d;
}

Bounds boundsOf(const ObjectData& d) {
  Bounds b;
  auto addStride = [&](const std::vector<float>& v, size_t stride) {
    for (size_t i = 0; i + 2 < v.size(); i += stride) b.add(QVector3D(v[i], v[i + 1], v[i + 2]));
  };
  addStride(d.surface.positions, 3);
  for (const Instance& in : d.model.balls) {
    // The ball reaches about 1.2 lattice units (its red faces) from its centre; column 0 has
    // the length of one lattice unit.
    const QVector3D c(in.matrix[12], in.matrix[13], in.matrix[14]);
    const float r = 1.25f * QVector3D(in.matrix[0], in.matrix[1], in.matrix[2]).length();
    b.add(c - QVector3D(r, r, r));
    b.add(c + QVector3D(r, r, r));
  }
  addStride(d.model.panelVertices, 10);
  addStride(d.overlay.points, 8);
  addStride(d.overlay.lines, 13);
  addStride(d.overlay.triangles, 7);
  return b;
}

}  // namespace studio::draw
