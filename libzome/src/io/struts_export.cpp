#include "zome/io/struts_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <Eigen/Dense>

#include "zome/angles.hpp"
#include "zome/error.hpp"
#include "zome/io/atomic_file.hpp"
#include "zome/io/bom.hpp"
#include "zome/io/mesh_export.hpp"
#include "zome/io/palette.hpp"
#include "zome/io/physical.hpp"

namespace zome::io {

void StrutSolidOptions::validate() const {
  if (!(crossSection > 0 && crossSection <= 1))
    throw OptionsError("StrutSolidOptions.crossSection = " + std::to_string(crossSection) + " is outside (0, 1]");
  if (!balls && !struts) throw OptionsError("StrutSolidOptions: balls and struts are both off, nothing to write");
}

namespace {

constexpr double kPhi = 1.6180339887498948482;

// Face distances of the uniform small rhombicosidodecahedron with unit edge: R² = (11 + 4√5)/4;
// a face with circumradius ρ lies at √(R² − ρ²). Square ρ² = 1/2, triangle 1/3, pentagon
// 1/(4 sin²36°). Normalised so that the square (blue) faces sit at 1 lattice unit.
double faceDistance(Color c) {
  const double R2 = (11.0 + 4.0 * std::sqrt(5.0)) / 4.0;
  const double s36 = std::sin(kPi / 5.0);
  const double square = std::sqrt(R2 - 0.5);
  switch (c) {
    case Color::Blue: return 1.0;
    case Color::Yellow: return std::sqrt(R2 - 1.0 / 3.0) / square;
    case Color::Red: return std::sqrt(R2 - 1.0 / (4.0 * s36 * s36)) / square;
  }
  return 1.0;
}

BallPolyhedron buildBall() {
  const Lattice& lat = Lattice::instance();
  std::vector<Eigen::Vector3d> n(kNumDirections);
  std::vector<double> d(kNumDirections);
  for (const Direction& dir : lat.directions()) {
    n[dir.index] = dir.unit;
    d[dir.index] = faceDistance(dir.color);
  }
  BallPolyhedron ball;
  // Vertices: every point where three face planes meet and no face plane is violated.
  for (int i = 0; i < kNumDirections; ++i)
    for (int j = i + 1; j < kNumDirections; ++j)
      for (int k = j + 1; k < kNumDirections; ++k) {
        Eigen::Matrix3d A;
        A.row(0) = n[i];
        A.row(1) = n[j];
        A.row(2) = n[k];
        if (std::fabs(A.determinant()) < 1e-6) continue;
        const Eigen::Vector3d x = A.partialPivLu().solve(Eigen::Vector3d(d[i], d[j], d[k]));
        bool inside = true;
        for (int f = 0; f < kNumDirections && inside; ++f) inside = n[f].dot(x) <= d[f] + 1e-7;
        if (!inside) continue;
        bool dup = false;
        for (const auto& v : ball.vertices) dup |= (v - x).norm() < 1e-6;
        if (!dup) ball.vertices.push_back(x);
      }
  for (int f = 0; f < kNumDirections; ++f) {
    std::vector<int> on;
    for (int v = 0; v < (int)ball.vertices.size(); ++v)
      if (std::fabs(n[f].dot(ball.vertices[v]) - d[f]) < 1e-6) on.push_back(v);
    if (on.size() < 3) continue;
    const Eigen::Vector3d c = n[f] * d[f];
    const Eigen::Vector3d e1 = (ball.vertices[on[0]] - c).normalized();
    const Eigen::Vector3d e2 = n[f].cross(e1);
    std::sort(on.begin(), on.end(), [&](int a, int b) {
      const Eigen::Vector3d pa = ball.vertices[a] - c, pb = ball.vertices[b] - c;
      return std::atan2(pa.dot(e2), pa.dot(e1)) < std::atan2(pb.dot(e2), pb.dot(e1));
    });
    ball.faces.push_back(on);
    ball.faceDirection.push_back(f);
    ball.faceDistance.push_back(d[f]);
  }
  ZOME_ASSERT(ball.vertices.size() == 60 && ball.faces.size() == 62, "the Zome ball must have 60 vertices and 62 faces");
  return ball;
}

struct Emitter {
  std::ostringstream out;
  int vertices = 0;
  std::string current;
  int v(const Eigen::Vector3d& p) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "v %.9g %.9g %.9g\n", p.x(), p.y(), p.z());
    out << buf;
    return ++vertices;  // OBJ indices are 1-based
  }
  void material(const std::string& m) {
    if (m != current) out << "usemtl " << m << "\n";
    current = m;
  }
  void f(const std::vector<int>& idx) {
    out << "f";
    for (int i : idx) out << " " << i;
    out << "\n";
  }
};

}  // namespace

const BallPolyhedron& ballPolyhedron() {
  static const BallPolyhedron ball = buildBall();
  return ball;
}

std::string strutsMtlText() {
  std::ostringstream out;
  out << "# libzome strut and ball materials\n";
  auto m = [&](const char* name, Rgb c) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "newmtl %s\nKa 0 0 0\nKd %.4g %.4g %.4g\nKs 0.2 0.2 0.2\nNs 40\nd 1\nillum 2\n", name,
                  c.rf(), c.gf(), c.bf());
    out << buf;
  };
  m("ball", ballColor());
  m("blue", strutColor(Color::Blue));
  m("yellow", strutColor(Color::Yellow));
  m("red", strutColor(Color::Red));
  return out.str();
}

std::string strutsObjText(const ZomeModel& model, const StrutSolidOptions& options, const std::string& mtlName) {
  options.validate();
  requireExportable(model);
  const Lattice& lat = Lattice::instance();
  const BallPolyhedron& ball = ballPolyhedron();
  const bool mm = options.units == SolidUnits::Millimetres;
  const double unit = mm ? kMmPerLatticeUnit : model.transform.scale;  // output length of one lattice unit
  const Eigen::Matrix3d& R = model.transform.rotation;
  auto place = [&](const GVec3& node) -> Eigen::Vector3d {
    return mm ? Eigen::Vector3d(R * node.toDouble() * kMmPerLatticeUnit) : model.transform.apply(node);
  };
  std::vector<int> faceOfDirection(kNumDirections, -1);
  for (size_t f = 0; f < ball.faces.size(); ++f) faceOfDirection[ball.faceDirection[f]] = (int)f;

  Emitter e;
  e.out << "# libzome physical model: " << model.nodes.size() << " balls; units: " << (mm ? "mm" : "world") << "\n";
  if (!mtlName.empty()) e.out << "mtllib " << mtlName << "\n";
  if (options.balls) {
    e.out << "g balls\n";
    e.material("ball");
    for (const GVec3& node : model.nodes) {
      const Eigen::Vector3d c = place(node);
      const int first = e.vertices + 1;
      for (const Eigen::Vector3d& v : ball.vertices) e.v(c + unit * (R * v));
      for (const auto& face : ball.faces) {
        std::vector<int> idx;
        for (int i : face) idx.push_back(first + i);
        e.f(idx);
      }
    }
  }
  if (options.struts) {
    e.out << "g struts\n";
    for (const ModelStrut& s : modelStruts(model)) {
      const Direction& dir = lat.direction(s.strut.direction);
      const int f = faceOfDirection[dir.index];
      const auto& face = ball.faces[f];
      const Eigen::Vector3d centre = dir.unit * ball.faceDistance[f];
      // Cross-section: the hole polygon shrunk about its centre; blue holes are squares on the
      // ball but Zometool's blue struts are golden rectangles, so squash the square across the
      // edges it shares with the neighbouring red (pentagonal) holes.
      std::vector<Eigen::Vector3d> section;
      for (int i : face) section.push_back(options.crossSection * (ball.vertices[i] - centre));
      if (dir.color == Color::Blue) {
        Eigen::Vector3d along = Eigen::Vector3d::Zero();
        for (size_t i = 0; i < face.size(); ++i) {
          const Eigen::Vector3d a = ball.vertices[face[i]], b = ball.vertices[face[(i + 1) % face.size()]];
          // The edge is shared with a red face if both ends lie on some red face plane.
          for (size_t g = 0; g < ball.faces.size(); ++g) {
            if (lat.direction(ball.faceDirection[g]).color != Color::Red) continue;
            const Eigen::Vector3d& nr = lat.direction(ball.faceDirection[g]).unit;
            if (std::fabs(nr.dot(a) - ball.faceDistance[g]) < 1e-6 && std::fabs(nr.dot(b) - ball.faceDistance[g]) < 1e-6)
              along = (b - a).normalized();
          }
        }
        const Eigen::Vector3d across = dir.unit.cross(along);
        for (Eigen::Vector3d& q : section) q = along * q.dot(along) + across * (q.dot(across) / kPhi);
      }
      e.material(colorName(dir.color));
      const Eigen::Vector3d a = place(model.nodes[s.from]), b = place(model.nodes[s.to]);
      const int n = (int)section.size();
      std::vector<int> start(n), end(n);
      for (int i = 0; i < n; ++i) {
        start[i] = e.v(a + unit * (R * (centre + section[i])));
        end[i] = e.v(b + unit * (R * (-centre + section[i])));
      }
      std::vector<int> cap(start.rbegin(), start.rend());
      e.f(cap);
      e.f(end);
      for (int i = 0; i < n; ++i) e.f({start[i], start[(i + 1) % n], end[(i + 1) % n], end[i]});
    }
  }
  return e.out.str();
}

void writeStrutsObj(const ZomeModel& model, const std::string& path, const StrutSolidOptions& options) {
  const std::string mtlPath = mtlPathFor(path);
  const size_t slash = mtlPath.find_last_of('/');
  const std::string obj = strutsObjText(model, options, slash == std::string::npos ? mtlPath : mtlPath.substr(slash + 1));
  writeFileAtomically(mtlPath, strutsMtlText());
  writeFileAtomically(path, obj);
}

}  // namespace zome::io
