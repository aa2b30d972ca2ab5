#include "zome/openmesh_gcc_warning.hpp"  // first: silences a GCC 12 false positive in OpenMesh
#include "zome/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Geometry>

#include "projection_cache.hpp"
#include "zome/angles.hpp"
#include "zome/cost.hpp"
#include "zome/error.hpp"

namespace zome {

void MetricsOptions::validate() const {
  auto fail = [](const std::string& field, double value, const std::string& range) {
    throw OptionsError("metrics option " + field + " = " + std::to_string(value) + " is invalid (" + range + ")");
  };
  if (samplesPerEdge < 1 || samplesPerEdge > 64) fail("samplesPerEdge", samplesPerEdge, "1..64");
  if (!(coverageRadius > 0) || !std::isfinite(coverageRadius)) fail("coverageRadius", coverageRadius, "> 0, units of b0");
  if (!(surfaceSpacing > 0) || !std::isfinite(surfaceSpacing)) fail("surfaceSpacing", surfaceSpacing, "> 0, units of b0");
  if (maxSurfaceSamples < 1) fail("maxSurfaceSamples", maxSurfaceSamples, ">= 1");
}

nlohmann::json ErrorMetrics::toJson() const {
  return {{"meanDistance", meanDistance},
          {"rmsDistance", rmsDistance},
          {"maxDistance", maxDistance},
          {"meanNormalDeviationDeg", meanNormalDeviationDeg},
          {"maxNormalDeviationDeg", maxNormalDeviationDeg},
          {"coverage", coverage},
          {"modelArea", modelArea},
          {"projectedArea", projectedArea},
          {"sheets", sheets},
          {"surfaceArea", surfaceArea},
          {"panelSamples", panelSamples},
          {"surfaceSamples", surfaceSamples}};
}

namespace {


Eigen::Vector3d pos(const TriMesh& m, TriMesh::VertexHandle v) {
  const auto& p = m.point(v);
  return {p[0], p[1], p[2]};
}

struct Face {
  Eigen::Vector3d a, b, c;
  double area;
  double longest;
};

}  // namespace

ErrorMetrics measureModel(const ZomeModel& model, const TriMesh& original, double b0World,
                          const MetricsOptions& options) {
  options.validate();
  if (!(b0World > 0) || !std::isfinite(b0World))
    throw OptionsError("metrics: b0World = " + std::to_string(b0World) + " is invalid (a positive length)");

  // The model's panels in world coordinates.
  const int nNodes = static_cast<int>(model.nodes.size());
  std::vector<std::vector<Eigen::Vector3d>> panels;
  panels.reserve(model.panels.size());
  for (size_t p = 0; p < model.panels.size(); ++p) {
    const auto& idx = model.panels[p];
    if (idx.size() != 3 && idx.size() != 4)
      throw InputError("model panel " + std::to_string(p) + " has " + std::to_string(idx.size()) +
                       " corners; panels are triangles or quads");
    std::vector<Eigen::Vector3d> corners;
    for (int i : idx) {
      if (i < 0 || i >= nNodes)
        throw InputError("model panel " + std::to_string(p) + " refers to node " + std::to_string(i) +
                         " (the model has " + std::to_string(nNodes) + " nodes)");
      corners.push_back(model.worldPosition(i));
    }
    panels.push_back(std::move(corners));
  }

  // The surface, garbage-collected if it has to be.
  TriMesh compact;
  const TriMesh* surface = &original;
  {
    size_t live = 0;
    for (auto f : original.faces()) (void)f, ++live;
    if (live != original.n_faces()) {
      compact = original;
      compact.garbage_collection();
      surface = &compact;
    }
  }
  const detail::MeshProjector projector(*surface);
  if (projector.empty()) throw InputError("metrics: the surface has no usable (non-degenerate) face");

  ErrorMetrics m;
  std::vector<Face> faces;
  faces.reserve(surface->n_faces());
  for (auto f : surface->faces()) {
    Eigen::Vector3d p[3];
    int k = 0;
    for (auto v : surface->fv_range(f)) p[k++] = pos(*surface, v);
    const double area = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    const double longest = std::max({(p[1] - p[0]).norm(), (p[2] - p[1]).norm(), (p[0] - p[2]).norm()});
    faces.push_back({p[0], p[1], p[2], std::isfinite(area) ? area : 0.0, longest});
    m.surfaceArea += faces.back().area;
  }

  // ---- model → surface: distances and normal deviation on panel samples.
  struct Sample {
    Eigen::Vector3d x;
    Eigen::Vector3d normal;  // the panel's (zero for a degenerate panel)
    double weight;
  };
  std::vector<Sample> samples;
  std::vector<std::array<Eigen::Vector3d, 3>> modelTriangles;
  for (const auto& c : panels) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < c.size(); ++i) n += c[i].cross(c[(i + 1) % c.size()]);
    const double area = 0.5 * n.norm();
    if (area > 0) n /= 2 * area;
    m.modelArea += area;
    const std::vector<Eigen::Vector3d> xs = panelSamples(c, options.samplesPerEdge);
    for (const auto& x : xs) samples.push_back({x, n, area / xs.size()});
    modelTriangles.push_back({c[0], c[1], c[2]});
    if (c.size() == 4) modelTriangles.push_back({c[0], c[2], c[3]});
  }
  m.panelSamples = static_cast<int>(samples.size());
  const long nSamples = static_cast<long>(samples.size());
  std::vector<double> dist(nSamples), dev(nSamples);
#ifdef _OPENMP
#pragma omp parallel for schedule(static)
#endif
  for (long i = 0; i < nSamples; ++i) {
    const detail::MeshProjection p = projector.project(samples[i].x);
    dist[i] = p.distance;
    dev[i] = std::acos(std::clamp(samples[i].normal.dot(p.normal), -1.0, 1.0)) * kRadToDeg;
  }
  // Sequential sums: the same figures whatever the thread count.
  double wSum = 0, dSum = 0, d2Sum = 0, devSum = 0;
  for (long i = 0; i < nSamples; ++i) {
    const double w = samples[i].weight;
    wSum += w;
    dSum += w * dist[i];
    d2Sum += w * dist[i] * dist[i];
    devSum += w * dev[i];
    m.projectedArea += w * std::cos(dev[i] / kRadToDeg);
    m.maxDistance = std::max(m.maxDistance, dist[i]);
    if (w > 0) m.maxNormalDeviationDeg = std::max(m.maxNormalDeviationDeg, dev[i]);
  }
  if (wSum > 0) {
    m.meanDistance = dSum / wSum / b0World;
    m.rmsDistance = std::sqrt(d2Sum / wSum) / b0World;
    m.meanNormalDeviationDeg = devSum / wSum;
  }
  m.maxDistance /= b0World;

  // ---- surface → model: coverage on area-weighted surface samples. Each face is cut into s²
  // congruent sub-triangles (s = ceil(longest edge / spacing)) sampled at their centroids.
  double spacing = options.surfaceSpacing * b0World;
  auto subdivisions = [&](const Face& f) {
    const double s = std::ceil(f.longest / spacing);
    return std::isfinite(s) ? static_cast<long>(std::clamp(s, 1.0, 4096.0)) : 1L;  // clamp before the cast
  };
  for (int round = 0; round < 8; ++round) {
    double total = 0;
    for (const Face& f : faces) total += double(subdivisions(f)) * subdivisions(f);
    if (total <= options.maxSurfaceSamples || total <= double(faces.size())) break;
    spacing *= std::sqrt(total / options.maxSurfaceSamples);
  }
  std::vector<Eigen::Vector3d> points;
  std::vector<double> weights;
  for (const Face& f : faces) {
    const long s = subdivisions(f);
    const double w = f.area / double(s * s);
    const Eigen::Vector3d u = (f.b - f.a) / double(s), v = (f.c - f.a) / double(s);
    for (long i = 0; i < s; ++i)
      for (long j = 0; i + j < s; ++j) {
        const Eigen::Vector3d base = f.a + double(i) * u + double(j) * v;
        points.push_back(base + (u + v) / 3.0);  // upward sub-triangle
        weights.push_back(w);
        if (i + j + 1 < s) {  // downward sub-triangle (base+u, base+u+v, base+v)
          points.push_back(base + 2.0 * (u + v) / 3.0);
          weights.push_back(w);
        }
      }
  }
  m.surfaceSamples = static_cast<int>(points.size());
  if (!modelTriangles.empty() && m.surfaceArea > 0) {
    const detail::TriangleTree tree(modelTriangles);
    if (!tree.empty()) {
      const double r2 = std::pow(options.coverageRadius * b0World, 2);
      const long nPoints = static_cast<long>(points.size());
      std::vector<char> covered(nPoints, 0);
#ifdef _OPENMP
#pragma omp parallel for schedule(static)
#endif
      for (long i = 0; i < nPoints; ++i) covered[i] = tree.closest(points[i]).squaredDistance <= r2;
      double coveredArea = 0;
      for (long i = 0; i < nPoints; ++i)
        if (covered[i]) coveredArea += weights[i];
      m.coverage = std::clamp(coveredArea / m.surfaceArea, 0.0, 1.0);
    }
  }
  if (m.coverage > 0 && m.surfaceArea > 0) m.sheets = m.projectedArea / (m.coverage * m.surfaceArea);
  return m;
}

std::vector<double> surfaceToModelDistances(const TriMesh& original, const ZomeModel& model) {
  const int nNodes = static_cast<int>(model.nodes.size());
  std::vector<std::array<Eigen::Vector3d, 3>> triangles;
  for (size_t p = 0; p < model.panels.size(); ++p) {
    const auto& idx = model.panels[p];
    if (idx.size() != 3 && idx.size() != 4)
      throw InputError("model panel " + std::to_string(p) + " has " + std::to_string(idx.size()) +
                       " corners; panels are triangles or quads");
    std::vector<Eigen::Vector3d> c;
    for (int i : idx) {
      if (i < 0 || i >= nNodes)
        throw InputError("model panel " + std::to_string(p) + " refers to node " + std::to_string(i) +
                         " (the model has " + std::to_string(nNodes) + " nodes)");
      c.push_back(model.worldPosition(i));
    }
    triangles.push_back({c[0], c[1], c[2]});
    if (c.size() == 4) triangles.push_back({c[0], c[2], c[3]});
  }
  const long n = static_cast<long>(original.n_vertices());
  std::vector<double> d(n, std::numeric_limits<double>::infinity());
  if (triangles.empty()) return d;
  const detail::TriangleTree tree(triangles);
  if (tree.empty()) return d;
#ifdef _OPENMP
#pragma omp parallel for schedule(static)
#endif
  for (long i = 0; i < n; ++i) d[i] = std::sqrt(tree.closest(pos(original, TriMesh::VertexHandle((int)i))).squaredDistance);
  return d;
}

double panelArea(const ZomeModel& model, const std::vector<int>& panel) {
  const Eigen::Vector3d p0 = model.worldPosition(panel[0]);
  Eigen::Vector3d twice = Eigen::Vector3d::Zero();
  for (size_t i = 1; i + 1 < panel.size(); ++i)
    twice += (model.worldPosition(panel[i]) - p0).cross(model.worldPosition(panel[i + 1]) - p0);
  return 0.5 * twice.norm();
}

double panelArea(const ZomeModel& model) {
  double area = 0;
  for (const std::vector<int>& p : model.panels) area += panelArea(model, p);
  return area;
}

}  // namespace zome
