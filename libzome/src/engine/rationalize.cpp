#include "zome/rationalize.hpp"

#include <Eigen/Geometry>

#include <array>
#include <atomic>
#include <chrono>
#include <exception>
#include <thread>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "zome/error.hpp"
#include "zome/grower.hpp"
#include "zome/lattice.hpp"
#include "zome/statistics.hpp"
#include "zome/surface.hpp"

namespace zome {

void RationalizeOptions::validate() const {
  auto bad = [](const std::string& field, double v, const std::string& range) {
    std::ostringstream s;
    s << field << " = " << v << " is out of range (" << range << ")";
    throw OptionsError(s.str());
  };
  if (!std::isfinite(faces) || faces < 0) bad("faces", faces, "a panel count >= 1");
  if (faces > 0 && faces < 1) bad("faces", faces, "a panel count >= 1");
  if (faces > 1e7) bad("faces", faces, "at most 10000000");
  if (!std::isfinite(scale) || scale < 0) bad("scale", scale, "a world length > 0");
  if (faces > 0 && scale > 0) throw OptionsError("faces and scale were both given: choose one (--faces N or --scale L)");
  if (!(std::isfinite(facesScale) && facesScale > 0)) bad("facesScale", facesScale, "> 0");
  if (!(std::isfinite(facesExponent) && facesExponent >= 1 && facesExponent <= 4))
    bad("facesExponent", facesExponent, "1..4");
  if (tries < 1 || tries > 16) bad("tries", tries, "1..16");
  if (seedVertex && *seedVertex < 0) bad("seedVertex", (double)*seedVertex, "a vertex index >= 0");
  if (seedVertex && seedPoint) throw OptionsError("seedVertex and seedPoint were both given: choose one");
  if (seedPoint && !seedPoint->allFinite()) throw OptionsError("seedPoint is not a finite point");
  if (!std::isfinite(limits.timeLimitSeconds) || limits.timeLimitSeconds < 0)
    bad("timeLimitSeconds", limits.timeLimitSeconds, "seconds >= 0 (0 = no limit)");
  // Validate the engine parameters with a placeholder scale (the real one is derived later).
  GrowOptions g = grow;
  g.b0World = 1.0;
  g.validate();
}

double meshArea(const TriMesh& mesh) {
  double a = 0;
  for (auto f : mesh.faces()) {
    auto h = mesh.halfedge_handle(f);
    const auto p0 = mesh.point(mesh.from_vertex_handle(h));
    const auto p1 = mesh.point(mesh.to_vertex_handle(h));
    const auto p2 = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)));
    a += 0.5 * ((p1 - p0) % (p2 - p0)).norm();
  }
  return a;
}

namespace {

}  // namespace

Eigen::Matrix3d tryRotation(int k) {
  // Try 0 keeps the given orientation; the others turn the lattice about a fixed axis that is no
  // symmetry axis of the node, by multiples of 0.7 rad (never a multiple of 2π), so no try is a
  // symmetric image of another.
  if (k == 0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(0.7 * k, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
}

double tryScore(const ErrorMetrics& m) {
  // One percent of coverage is worth 0.04 b0 of mean distance.
  return m.coverage - 0.25 * m.meanDistance;
}

RationalizeResult rationalize(const TriMesh& input, const RationalizeOptions& options, Observer* observer) {
  const auto t0 = std::chrono::steady_clock::now();
  options.validate();
  RationalizeResult result;
  const double area = meshArea(input);
  if (!(area > 0) || !std::isfinite(area)) throw InputError("the surface has no area");
  const double faces = options.scale > 0 ? 0 : (options.faces > 0 ? options.faces : 500.0);
  // faces ≈ facesScale · (√area / b0)^facesExponent (measured on the shared disks, docs/engine.md).
  const double b0 = options.scale > 0 ? options.scale
                                      : std::sqrt(area) * std::pow(options.facesScale / faces, 1.0 / options.facesExponent);
  result.b0World = b0;
  // A scale far too small for the surface would mean millions of panels and hours of growing:
  // refuse it up front, with the estimate, rather than grow until a limit stops it.
  const double expectedFaces = options.facesScale * std::pow(std::sqrt(area) / b0, options.facesExponent);
  if (!(expectedFaces <= (double)options.grow.maxPanels)) {
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "the scale is too small for this surface: b0 = %g world units gives about %.3g panels, more than "
                  "the limit of %d; choose a larger --scale or --height/--width, or fewer --faces",
                  b0, expectedFaces, options.grow.maxPanels);
    throw OptionsError(msg);
  }

  SurfaceOptions so;
  so.targetEdgeLength = b0 / 4;
  so.allowRemesh = options.allowRemesh;
  Surface surface(input, so);
  Eigen::Vector3d start;
  if (options.seedVertex) {
    if (*options.seedVertex >= (long)input.n_vertices())
      throw OptionsError("seedVertex = " + std::to_string(*options.seedVertex) + " is out of range (the surface has " +
                         std::to_string(input.n_vertices()) + " vertices)");
    surface.setStartVertex((int)*options.seedVertex);
    const auto p = input.point(TriMesh::VertexHandle((int)*options.seedVertex));
    start = Eigen::Vector3d(p[0], p[1], p[2]);
  } else if (options.seedPoint) {
    surface.setStart(*options.seedPoint);
    start = *options.seedPoint;
  } else {
    start = surface.harmonicCentre();
    surface.setStart(start);
  }
  start = surface.project(start).point;  // the first node lies on S

  GrowOptions g = options.grow;
  g.b0World = b0;
  g.start = start;

  // Tries: the same growth under different global node orientations (try 0: the given one),
  // each on its own thread; the best model by tryScore() wins. Growth is chaotic — one early fill
  // decides whether the front passes a feature or leaves a hole — so a second orientation often
  // recovers what the first lost. Each try is deterministic and the choice compares exact
  // figures, so the result does not depend on the thread count.
  struct Try {
    ZomeModel model;
    GrowStats stats;
    ErrorMetrics metrics;
    std::vector<RepairRecord> repairs;
    Eigen::Matrix3d rotation;
  };
  const int tries = options.tries;
  std::vector<Try> done(tries);
  std::vector<std::exception_ptr> errors(tries);
  auto grow = [&](int k) {
    try {
      GrowOptions gk = g;
      gk.rotation = tryRotation(k) * g.rotation;
      if (tries > 1) gk.threads = 1;  // the tries are the parallelism
      Grower grower(surface, gk, k == 0 ? observer : nullptr);
      grower.run(options.limits);
      done[k] = {grower.model(), grower.stats(), {}, grower.repairs(), gk.rotation};
      done[k].metrics = measureModel(done[k].model, input, b0);
    } catch (...) {
      errors[k] = std::current_exception();
    }
  };
  if (tries == 1) {
    grow(0);
  } else {
    const int workers = std::max(1, std::min(tries, g.threads > 0 ? g.threads : (int)std::thread::hardware_concurrency()));
    std::atomic<int> next{0};
    std::vector<std::thread> pool;
    for (int w = 0; w < workers; ++w)
      pool.emplace_back([&] {
        for (int k; (k = next.fetch_add(1)) < tries;) grow(k);
      });
    for (auto& t : pool) t.join();
  }
  // A try that failed (e.g. no panel fits at the start in its orientation) is skipped; only when
  // every try failed is the first error reported.
  int chosen = -1;
  for (int k = 0; k < tries; ++k)
    if (!errors[k] && (chosen < 0 || tryScore(done[k].metrics) > tryScore(done[chosen].metrics))) chosen = k;
  if (chosen < 0) std::rethrow_exception(errors[0]);
  result.model = std::move(done[chosen].model);
  result.stats = done[chosen].stats;
  result.metrics = done[chosen].metrics;
  g.rotation = done[chosen].rotation;
  nlohmann::json triesJson = nlohmann::json::array();
  for (int k = 0; k < tries; ++k)
    if (errors[k]) {
      std::string what = "failed";
      try {
        std::rethrow_exception(errors[k]);
      } catch (const std::exception& e) {
        what = e.what();
      } catch (...) {
      }
      triesJson.push_back({{"error", what}});
    } else {
      triesJson.push_back({{"faces", done[k].model.panels.size()},
                           {"coverage", done[k].metrics.coverage},
                           {"meanDistance", done[k].metrics.meanDistance},
                           {"score", tryScore(done[k].metrics)}});
    }

  const auto t1 = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(t1 - t0).count();
  const ModelStatistics st = computeStatistics(result.model);
  nlohmann::json params = g.toJson();
  params["faces"] = options.faces;
  params["scale"] = options.scale;
  params["facesScale"] = options.facesScale;
  params["facesExponent"] = options.facesExponent;
  params["timeLimitSeconds"] = options.limits.timeLimitSeconds;
  if (options.seedVertex) params["seedVertex"] = *options.seedVertex;
  if (options.seedPoint) params["seedPoint"] = {options.seedPoint->x(), options.seedPoint->y(), options.seedPoint->z()};
  params["tries"] = tries;
  params["rotation"] = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) params["rotation"].push_back({g.rotation(r, 0), g.rotation(r, 1), g.rotation(r, 2)});
  nlohmann::json repairs = nlohmann::json::array();
  for (const RepairRecord& r : done[chosen].repairs)
    repairs.push_back({{"step", r.step},
                       {"where", {r.where.x(), r.where.y(), r.where.z()}},
                       {"radius", r.radius},
                       {"level", r.level},
                       {"panelsRemoved", r.panelsRemoved}});
  nlohmann::json& rep = result.report;
  rep["faces"] = st.faces;
  rep["triangles"] = st.triangles;
  rep["quads"] = st.quads;
  rep["quadToTri"] = st.triangles > 0 ? (double)st.quads / (double)st.triangles : 0.0;
  rep["nodes"] = st.nodes;
  rep["percentRed"] = st.percentRed;
  rep["percentBlue"] = st.percentBlue;
  rep["percentYellow"] = st.percentYellow;
  rep["statistics"] = st.toJson();
  rep["fixes"] = result.stats.repairs;
  rep["repairs"] = repairs;
  rep["seconds"] = seconds;
  rep["growSeconds"] = result.stats.seconds;
  rep["stopReason"] = result.stats.stopReason;
  rep["b0World"] = b0;
  rep["surfaceArea"] = area;
  rep["remeshed"] = surface.wasRemeshed();
  rep["surfacePreparation"] = {{"reason", surface.preparation().reason},
                               {"simplified", surface.preparation().simplified},
                               {"inputFaces", surface.preparation().inputFaces},
                               {"workingFaces", surface.preparation().workingFaces}};
  rep["start"] = {start.x(), start.y(), start.z()};
  rep["parameters"] = params;
  rep["error"] = result.metrics.toJson();
  rep["engine"] = result.stats.toJson();
  rep["chosenTry"] = chosen;
  rep["tries"] = triesJson;
  // Provenance in the model file too (no timings there, so that files are reproducible).
  result.model.extra["parameters"] = params;
  result.model.extra["b0World"] = b0;
  return result;
}

}  // namespace zome
