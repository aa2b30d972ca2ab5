#include "zome/faces_calibration.hpp"


#include <chrono>
#include <cmath>
#include <exception>
#include <thread>
#include <vector>

#include "zome/error.hpp"
#include "zome/grower.hpp"
#include "zome/metrics.hpp"
#include "zome/rationalize.hpp"
#include "zome/session.hpp"
#include "zome/surface.hpp"

namespace zome {

nlohmann::json FacesCalibration::toJson(bool withTime) const {
  nlohmann::json gs = nlohmann::json::array();
  for (const FacesCalibrationGrowth& g : growths)
    gs.push_back({{"panels", g.panels},
                  {"panelArea", g.panelArea},
                  {"estimatedFaces", g.estimatedFaces},
                  {"wholeSurface", g.wholeSurface}});
  nlohmann::json j = {{"targetFaces", targetFaces},
                      {"share", share},
                      {"lawB0", lawB0},
                      {"b0", b0},
                      {"estimatedFaces", estimatedFaces},
                      {"growths", gs}};
  if (withTime) j["seconds"] = seconds;
  return j;
}

FacesCalibration calibrateFaces(const TriMesh& mesh, double area, const RationalizeOptions& options, double lawB0,
                                const std::atomic<bool>* cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  FacesCalibration c;
  c.targetFaces = options.targetFaces();
  c.share = options.facesCalibration;
  c.lawB0 = c.b0 = lawB0;
  const long wanted = std::max(kMinCalibrationPanels, (long)std::ceil(options.facesCalibration * c.targetFaces));
  // The surface as the run at lawB0 would prepare it, seeded at its harmonic centre: the figures
  // then depend on the surface and the engine parameters only, not on the seed of the run.
  SurfaceOptions so;
  so.targetEdgeLength = kWorkingEdgePerB0 * lawB0;  // as Session prepares it
  so.allowRemesh = options.allowRemesh;
  so.cacheEntries = 0;  // as in Session: the engine's SurfaceCache is the cache
  Surface surface(mesh, so);
  const Eigen::Vector3d centre = surface.harmonicCentre();
  surface.setStart(centre);
  const Eigen::Vector3d start = surface.project(centre).point;

  // One growth per orientation; each stops after `wanted` panels, at the end of the surface, or
  // when no panel fits at the start (then it has no estimate).
  auto grow = [&](int k, FacesCalibrationGrowth& out) {
    GrowOptions g = options.grow;
    g.b0World = lawB0;
    g.start = start;
    g.rotation = tryRotation(k) * options.grow.rotation;
    g.symmetric = false;
    g.threads = 1;  // the orientations are the parallelism
    Grower grower(surface, g);
    bool more = true;
    try {
      while (grower.state().livePanels() < wanted && (more = grower.step()))
        if (cancel && cancel->load()) return;
    } catch (const InputError&) {
      return;
    }
    const ZomeModel model = grower.model();
    out.panels = (long)model.panels.size();
    out.panelArea = panelArea(model);
    if (out.panels == 0 || !(out.panelArea > 0)) return;
    out.wholeSurface = !more;
    // A whole model counts itself; a part predicts the whole from its mean panel area.
    out.estimatedFaces =
        out.wholeSurface ? (double)out.panels : kModelAreaPerSurfaceArea * area * out.panels / out.panelArea;
  };
  c.growths.resize(kCalibrationOrientations);
  std::vector<std::exception_ptr> errors(kCalibrationOrientations);
  auto growCaught = [&](int k) {
    try {
      grow(k, c.growths[k]);
    } catch (...) {
      errors[k] = std::current_exception();
    }
  };
  // Each on a thread of its own (a grower sets its thread's OpenMP thread count, which must not
  // stay set on the caller's), in parallel unless the run was asked for one thread (the figures
  // are the same either way).
  std::vector<std::thread> threads;
  for (int k = 0; k < kCalibrationOrientations; ++k) {
    threads.emplace_back(growCaught, k);
    if (options.grow.threads == 1) threads.back().join();
  }
  for (auto& t : threads)
    if (t.joinable()) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  if (cancel && cancel->load()) return c;

  double logSum = 0;
  int counted = 0;
  for (const FacesCalibrationGrowth& g : c.growths)
    if (g.estimatedFaces > 0) logSum += std::log(g.estimatedFaces), ++counted;
  if (counted == 0) return c;  // no panel fits at the start: the run reports it
  c.estimatedFaces = std::exp(logSum / counted);
  // Locally the count goes as b0^−facesExponent (the law's exponent).
  c.b0 = lawB0 * std::pow(c.estimatedFaces / c.targetFaces, 1.0 / options.facesExponent);
  c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return c;
}

}  // namespace zome
