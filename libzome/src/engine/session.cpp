#include "zome/openmesh_gcc_warning.hpp"  // first: silences a GCC 12 false positive in OpenMesh
#include "zome/session.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <future>
#include <limits>
#include <mutex>
#include <thread>

#include "zome/checkpoint.hpp"
#include "zome/error.hpp"
#include "zome/faces_calibration.hpp"
#include "zome/faces_correction.hpp"
#include "zome/grower.hpp"
#include "zome/inspect.hpp"
#include "zome/intersect.hpp"
#include "zome/io/atomic_file.hpp"
#include "zome/io/physical.hpp"
#include "zome/metrics.hpp"
#include "zome/open_holes.hpp"
#include "zome/panels.hpp"
#include "zome/parameters.hpp"
#include "zome/prepare_input.hpp"
#include "zome/statistics.hpp"
#include "zome/surface.hpp"
#include "zome/symmetry.hpp"

namespace zome {

namespace {

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

Eigen::Vector3d vertexPoint(const TriMesh& m, long i) {
  const auto p = m.point(TriMesh::VertexHandle((int)i));
  return {p[0], p[1], p[2]};
}

// The model of a grower: in symmetry mode the grown half merged with its mirror image.
ZomeModel modelOf(const Grower& g) {
  return g.options().symmetric ? mirrorHalfModel(g.model(), g.mergedAcrossPlane()) : g.model();
}

// The law's share for the surface's shape (docs/engine.md, "Panel count", "Smooth surfaces"):
// where S bends little, the fills cover it with larger quads, so the same b0 gives fewer panels.
// Measured over 42 one-try runs: the hemisphere (M = ∫|H| dA / √area = 2.5) and Nefertiti (5.2)
// grew 15 % and 12 % fewer panels than the law, the five surfaces with M of 9.6–16.4 within
// +1 … +7 %. So below M = kSmoothCurvature the law expects 1 − facesSmoothness ·
// ln(kSmoothCurvature / M) of its count (hemisphere: 0.83, Nefertiti: 0.94), and at or above it
// the law as it was fitted. Only where a panel bends little over S, though: at 100–200 faces the
// hemisphere's b0 is a fifth of its radius or more, and the law alone was within ±6 % there
// (the term gave +18 … +35 %). `bending` is the mean |H| times the law's b0.
constexpr double kSmoothCurvature = 8;
constexpr double kFlatPanelBending = 0.2;
constexpr double kLeastLawShare = 0.5;

double lawShare(const RationalizeOptions& o, double curvature, double bending) {
  if (!(o.facesSmoothness > 0) || !(curvature > 0) || curvature >= kSmoothCurvature || !(bending < kFlatPanelBending))
    return 1;
  return std::max(kLeastLawShare, 1 - o.facesSmoothness * std::log(kSmoothCurvature / curvature));
}

// b0 from the scale request: an explicit scale, a real height/width (the input's world extent
// along Y/X becomes that long when built), or the measured panel count law for `faces`, times
// the share for the surface's shape (which the Session may then correct by a calibration
// growth, faces_calibration.hpp).
double resolveB0(const TriMesh& input, double area, double share, const RationalizeOptions& o) {
  if (o.scale > 0) return o.scale;
  if (o.heightMetres > 0 || o.widthMetres > 0) {
    const int axis = o.heightMetres > 0 ? 1 : 0;
    double lo = 0, hi = 0;
    bool first = true;
    for (auto v : input.vertices()) {
      const double c = input.point(v)[axis];
      if (first || c < lo) lo = c;
      if (first || c > hi) hi = c;
      first = false;
    }
    const double extent = hi - lo;
    if (!(extent > 0))
      throw InputError(std::string("the surface has no extent along world ") +
                       (axis == 1 ? "Y (for a real height)" : "X (for a real width)"));
    return io::b0WorldForPhysicalSize(extent, axis == 1 ? o.heightMetres : o.widthMetres);
  }
  const double faces = o.targetFaces();
  // faces ≈ share · facesScale · (√area / b0)^facesExponent (measured on the shared disks, docs/engine.md).
  return std::sqrt(area) * std::pow(share * o.facesScale / faces, 1.0 / o.facesExponent);
}

// The panel count law's estimate at b0: what the panel limit is held against.
double lawFaces(const RationalizeOptions& o, double area, double share, double b0) {
  return share * o.facesScale * std::pow(std::sqrt(area) / b0, o.facesExponent);
}

// Is b0 chosen by the panel count law (and corrected by a calibration growth)?
bool calibrated(const RationalizeOptions& o) { return o.scaleFromFaces() && o.facesCalibration > 0; }

// The engine parameters a calibration growth depends on (all that change a model, and the rotation).
nlohmann::json calibrationEngine(const GrowOptions& g) {
  nlohmann::json j = g.toJson();
  j.erase("b0World");
  j.erase("start");
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) j["rotation"].push_back(g.rotation(r, c));
  return j;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
struct Session::Impl {
  TriMesh input;  // the ORIGINAL input: seed indices, field() and nearestVertex() refer to it
  // Set when the input is not a disk: the CLI's repairs (prepare_input.hpp); the surface, the
  // scale, the metrics and the filled holes then refer to the repaired mesh, as in the CLI.
  std::optional<PreparedInput> repair;
  const TriMesh& mesh() const { return repair ? repair->prepared.mesh : input; }
  RationalizeOptions options;  // as prepared (scale fields authoritative); seed fields follow the seed
  double area = 0, b0 = 0, prepareSeconds = 0;
  double curvature = 0;  // ∫|H| dA / √area of the surface grown on (the panel count law's shape term)
  double lawShare = 1;   // the law's share of its count for that shape (1: the law as fitted)
  std::optional<FacesCalibration> facesCalibration;  // b0 chosen by `faces` with a calibration
  std::unique_ptr<Surface> surface;
  SeedKind seedKind = SeedKind::Centre;
  long seedVertex = -1;
  Eigen::Vector3d seedPoint = Eigen::Vector3d::Zero();
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  long centreVertex = -1;
  std::atomic<int> unfinishedGrowths{0};
  // Symmetry mode (options.symmetry): the checked plane, its section, the start on S ∩ Σ and the
  // section-aligned turns of the tries (docs/symmetry.md); recomputed with the seed.
  std::optional<SymmetrySetup> symmetry;

  // The working surface at b0 (its edge length follows b0).
  void prepareSurface() {
    SurfaceOptions so;
    so.targetEdgeLength = kWorkingEdgePerB0 * b0;
    so.allowRemesh = options.allowRemesh;
    // No projection cache by world point: the engine's SurfaceCache keeps every projection by its
    // exact lattice key, so that second cache hit 423 of 322 755 queries (bunny head, 500 faces)
    // and cost a lock, a hash and an insert per projection (it changes speed, never results).
    so.cacheEntries = 0;
    surface = std::make_unique<Surface>(mesh(), so);
    centreVertex = zome::nearestVertex(input, surface->harmonicCentre());  // an ORIGINAL vertex
  }

  void requireIdle() const {
    if (unfinishedGrowths.load() > 0)
      throw OptionsError("a growth of this session is unfinished: finish or delete it before choosing another seed");
  }
  // The same order of operations as the pipeline always had: the field from the seed, then the
  // start projected onto S (the first node lies on S).
  void applySeed() {
    Eigen::Vector3d s;
    if (seedKind == SeedKind::Vertex && repair) {
      // The repairs renumbered the vertices: the start is the surface point nearest the vertex (the CLI's way).
      s = repair->inputPoint(seedVertex);
      surface->setStart(s);
    } else if (seedKind == SeedKind::Vertex) {
      surface->setStartVertex((int)seedVertex);
      s = vertexPoint(input, seedVertex);
    } else if (seedKind == SeedKind::Point) {
      surface->setStart(seedPoint);
      s = seedPoint;
    } else {
      s = surface->harmonicCentre();
      surface->setStart(s);
    }
    start = surface->project(s).point;
    symmetry.reset();
    if (options.symmetry.enabled) {
      // Σ given or fitted, refused when S is not symmetric about it; the start moves to the point of
      // S ∩ Σ closest to the seed and the field is computed from there.
      symmetry = prepareSymmetry(mesh(), *surface, options.symmetry, start, 16);
      start = symmetry->start;
      surface->setStart(start);
    }
    options.seedVertex.reset();
    options.seedPoint.reset();
    // On a repaired input a vertex seed is run as its point, as the CLI runs it (the same parameters).
    if (seedKind == SeedKind::Vertex && repair) options.seedPoint = repair->inputPoint(seedVertex);
    else if (seedKind == SeedKind::Vertex) options.seedVertex = seedVertex;
    if (seedKind == SeedKind::Point) options.seedPoint = seedPoint;
  }
};

Session::Session(const TriMesh& input, const RationalizeOptions& options) : impl_(std::make_unique<Impl>()) {
  const auto t0 = std::chrono::steady_clock::now();
  options.validate();
  // The process-wide tables (panels, node intersections) do not depend on the input. With a
  // second core allowed they are built while the surface is prepared (remeshing is serial)
  // instead of inside the first fills; an early throw still waits for them (the future's
  // destructor), so no thread outlives the call.
  std::future<void> tables;
  if (options.grow.threads != 1 && std::thread::hardware_concurrency() > 1)
    tables = std::async(std::launch::async, [] {
      PanelTable::instance();
      NodeIntersectionTable::instance().buildAll();
    });
  Impl& m = *impl_;
  m.input = input;
  m.options = options;
  {
    // What is not a disk gets the CLI's repairs, so the studio grows on what `zome rationalize` does.
    PolygonSoup soup = polygonSoup(input);
    if (!inspectPolygons(soup).isDisk()) m.repair = prepareInput(soup);
  }
  const TriMesh& mesh = m.mesh();
  m.area = meshArea(mesh);
  if (!(m.area > 0) || !std::isfinite(m.area)) throw InputError("the surface has no area");
  m.curvature = totalMeanCurvature(mesh) / std::sqrt(m.area);
  const double lawB0 = resolveB0(mesh, m.area, 1, options);
  m.lawShare = lawShare(options, m.curvature, m.curvature / std::sqrt(m.area) * lawB0);
  m.b0 = resolveB0(mesh, m.area, m.lawShare, options);
  // A scale far too small for the surface would mean millions of panels and hours of growing:
  // refuse it up front, with the estimate, rather than grow until a limit stops it.
  const double expectedFaces = lawFaces(options, m.area, m.lawShare, m.b0);
  if (!(expectedFaces <= (double)options.grow.maxPanels)) {
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "the scale is too small for this surface: b0 = %g world units gives about %.3g panels, more than "
                  "the limit of %d; choose a larger --scale or --height/--width, or fewer --faces",
                  m.b0, expectedFaces, options.grow.maxPanels);
    throw OptionsError(msg);
  }
  if (calibrated(options)) {
    m.facesCalibration = calibrateFaces(mesh, m.area, options, m.b0, options.limits.cancel);
    m.b0 = m.facesCalibration->b0;
  }
  m.prepareSurface();
  if (options.seedVertex) {
    if (*options.seedVertex >= (long)input.n_vertices())
      throw OptionsError("seedVertex = " + std::to_string(*options.seedVertex) + " is out of range (the surface has " +
                         std::to_string(input.n_vertices()) + " vertices)");
    m.seedKind = SeedKind::Vertex;
    m.seedVertex = *options.seedVertex;
  } else if (options.seedPoint) {
    m.seedKind = SeedKind::Point;
    m.seedPoint = *options.seedPoint;
  }
  m.applySeed();
  if (tables.valid()) tables.get();
  m.prepareSeconds = seconds(t0);
}

Session::Session(const Session& first, double b0) : impl_(std::make_unique<Impl>()) {
  const auto t0 = std::chrono::steady_clock::now();
  const Impl& f = *first.impl_;
  Impl& m = *impl_;
  m.input = f.input;
  m.repair = f.repair;
  m.options = f.options;
  m.area = f.area;
  m.curvature = f.curvature;
  m.lawShare = f.lawShare;
  m.b0 = b0;
  m.facesCalibration = f.facesCalibration;  // how the first growth's b0 was chosen
  m.prepareSurface();
  m.seedKind = f.seedKind;
  m.seedVertex = f.seedVertex;
  m.seedPoint = f.seedPoint;
  m.applySeed();
  m.prepareSeconds = seconds(t0);
}

std::unique_ptr<Session> Session::facesCorrection(const FacesCorrection& sofar,
                                                  const RationalizeOptions& options) const {
  if (!sameScale(options)) throw OptionsError("facesCorrection: the options are not of this session's scale");
  const std::optional<double> b0 = nextFacesB0(options, sofar);
  if (!b0) return nullptr;
  // Not past the panel limit the first session was held to (a count far too low asks for a much
  // smaller b0: the first growth stopped at a feature, and the whole surface would be too many).
  if (!(lawFaces(options, impl_->area, impl_->lawShare, *b0) <= (double)options.grow.maxPanels)) return nullptr;
  return std::unique_ptr<Session>(new Session(*this, *b0));
}

Session::~Session() = default;

const TriMesh& Session::input() const { return impl_->input; }
const PreparedInput* Session::repairs() const { return impl_->repair ? &*impl_->repair : nullptr; }
const Surface& Session::surface() const { return *impl_->surface; }
double Session::b0World() const { return impl_->b0; }
const FacesCalibration* Session::facesCalibration() const {
  return impl_->facesCalibration ? &*impl_->facesCalibration : nullptr;
}
double Session::area() const { return impl_->area; }
double Session::surfaceCurvature() const { return impl_->curvature; }
double Session::facesLawShare() const { return impl_->lawShare; }
double Session::prepareSeconds() const { return impl_->prepareSeconds; }
const RationalizeOptions& Session::options() const { return impl_->options; }

bool Session::sameScale(const RationalizeOptions& o) const {
  const RationalizeOptions& s = impl_->options;
  return o.faces == s.faces && o.scale == s.scale && o.heightMetres == s.heightMetres &&
         o.widthMetres == s.widthMetres && o.facesScale == s.facesScale && o.facesExponent == s.facesExponent &&
         o.facesSmoothness == s.facesSmoothness &&
         o.allowRemesh == s.allowRemesh && o.facesCalibration == s.facesCalibration &&
         // The calibration grew with the session's engine parameters: other ones may choose another b0.
         (!calibrated(s) || calibrationEngine(o.grow) == calibrationEngine(s.grow));
}

void Session::setSeedVertex(long i) {
  impl_->requireIdle();
  if (i < 0 || i >= (long)impl_->input.n_vertices())
    throw OptionsError("seedVertex = " + std::to_string(i) + " is out of range (the surface has " +
                       std::to_string(impl_->input.n_vertices()) + " vertices)");
  impl_->seedKind = SeedKind::Vertex;
  impl_->seedVertex = i;
  impl_->applySeed();
}

void Session::setSeedPoint(const Eigen::Vector3d& p) {
  impl_->requireIdle();
  if (!p.allFinite()) throw OptionsError("seedPoint is not a finite point");
  impl_->seedKind = SeedKind::Point;
  impl_->seedVertex = -1;
  impl_->seedPoint = p;
  impl_->applySeed();
}

void Session::setSeedCentre() {
  impl_->requireIdle();
  impl_->seedKind = SeedKind::Centre;
  impl_->seedVertex = -1;
  impl_->applySeed();
}

SeedKind Session::seedKind() const { return impl_->seedKind; }
long Session::seedVertex() const { return impl_->seedKind == SeedKind::Vertex ? impl_->seedVertex : -1; }
std::optional<Eigen::Vector3d> Session::seedPoint() const {
  if (impl_->seedKind != SeedKind::Point) return std::nullopt;
  return impl_->seedPoint;
}
Eigen::Vector3d Session::startPoint() const { return impl_->start; }
Eigen::Vector3d Session::harmonicCentre() const { return impl_->surface->harmonicCentre(); }
long Session::harmonicCentreVertex() const { return impl_->centreVertex; }

long nearestVertex(const TriMesh& mesh, const Eigen::Vector3d& p) {
  if (!p.allFinite()) return -1;
  long best = -1;
  double bestD = std::numeric_limits<double>::infinity();
  for (auto v : mesh.vertices()) {
    const double d = (vertexPoint(mesh, v.idx()) - p).squaredNorm();
    if (d < bestD) best = v.idx(), bestD = d;  // strict: ties keep the lowest index
  }
  return best;
}

long Session::nearestVertex(const Eigen::Vector3d& p) const { return zome::nearestVertex(impl_->input, p); }

std::vector<double> Session::field() const {
  std::vector<double> g;
  g.reserve(impl_->input.n_vertices());
  for (auto v : impl_->input.vertices()) g.push_back(impl_->surface->project(vertexPoint(impl_->input, v.idx())).field);
  return g;
}

// ---------------------------------------------------------------------------------------------

struct Growth::Impl {
  struct Try {
    std::unique_ptr<Grower> grower;
    GrowOptions options;
    ZomeModel model;
    GrowStats stats;
    ErrorMetrics metrics;
    std::vector<RepairRecord> repairs;
    std::exception_ptr error;
    bool measured = false;
    std::unique_ptr<StepLog> log;  // with a checkpoint path: what every step decided
  };

  Session::Impl& session;
  RationalizeOptions options;  // scale and seed of the session, engine/tries/limits of start()
  GrowOptions g;               // b0World and start filled in, the caller's rotation
  Observer* user = nullptr;
  bool live = true;
  std::chrono::steady_clock::time_point t0;
  StartEvent startEvent;
  std::vector<Try> tries;
  std::atomic<bool> cancel{false};
  std::atomic<bool> paused{false};
  std::atomic<long> stepsAllowed{0};
  std::mutex pauseMutex;
  std::condition_variable pauseChanged;
  const std::atomic<bool>* externalCancel = nullptr;  // of the current run()/finish()
  std::vector<std::thread> background;
  std::atomic<int> backgroundLeft{0};
  std::mutex waitMutex;
  std::condition_variable waitDone;
  std::unique_ptr<Observer> relay;
  bool observedFailed = false;
  bool finished = false;
  bool counted = true;  // still counted in session.unfinishedGrowths
  RationalizeResult result;
  int chosen = -1;

  mutable std::mutex snapMutex;
  GrowthSnapshot snap;
  std::atomic<long> snapVersion{0};
  long snapFills = -1, snapRepairs = -1;
  std::chrono::steady_clock::time_point lastSnap;

  explicit Impl(Session::Impl& s) : session(s) {}

  Grower& observed() { return *tries[0].grower; }

  // Several tries: each grows on one core while all grow; a try left alone takes the cores the
  // finished ones freed (Grower::followThreads; the result does not depend on it).
  std::atomic<int> threadsPerTry{1};
  std::atomic<int> growingTries{0};
  int cores = 1;
  bool observedEnded = false;
  void tryEnded() {
    const int left = growingTries.fetch_sub(1) - 1;
    threadsPerTry.store(std::max(1, cores / std::max(1, left)));
  }
  void observedTryEnded() {  // once: a failed or finished observed try may be seen more than once
    if (observedEnded) return;
    observedEnded = true;
    tryEnded();
  }

  // Checkpoints (checkpoint.hpp): the run's identity, and the time of the last save.
  Checkpoint identity;
  std::chrono::steady_clock::time_point lastCheckpoint;

  // Saves every try's step log (driving thread only): when forced, or when the interval passed.
  void saveCheckpoint(bool force) {
    const CheckpointOptions& c = options.checkpoint;
    if (c.path.empty()) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && std::chrono::duration<double>(now - lastCheckpoint).count() < c.intervalSeconds) return;
    Checkpoint k = identity;
    k.tries.clear();
    for (const Try& t : tries) k.tries.push_back(t.log ? t.log->copy() : std::vector<StepRecord>());
    io::writeFileAtomically(c.path, k.serialize());
    lastCheckpoint = now;
  }

  bool cancelRequested() const {
    return cancel.load() || (externalCancel && externalCancel->load()) ||
           (options.limits.cancel && options.limits.cancel->load()) || (user && user->cancelRequested());
  }

  // Copies the observed model when a fill or repair was committed since the last copy (at most
  // every `interval` seconds unless forced).
  void refreshSnapshot(bool force, double interval) {
    if (!live || observedFailed) return;
    const Grower& gr = *tries[0].grower;
    const GrowStats& st = gr.stats();
    const bool changed = st.fills != snapFills || st.repairs != snapRepairs || gr.done() != snap.done;
    if (!changed && !force) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && std::chrono::duration<double>(now - lastSnap).count() < interval) return;
    GrowthSnapshot s;
    s.model = modelOf(gr);
    s.stats = st;
    if (gr.state().frontSize() > 0)
      for (int v : gr.state().frontLoop()) s.front.push_back(gr.state().position(v));
    s.done = gr.done();
    s.progress = s.done ? 1.0 : std::min(1.0, panelArea(s.model) / std::max(session.area, 1e-300));
    s.version = snapVersion.load() + 1;
    {
      std::lock_guard<std::mutex> lock(snapMutex);
      snap = std::move(s);
    }
    snapVersion.store(snap.version);
    snapFills = st.fills;
    snapRepairs = st.repairs;
    lastSnap = now;
  }

  double interval = 0.02;

  // Between two steps of run()/finish(): wait while paused (a Step lets one through).
  void waitWhilePaused() {
    if (!paused.load()) return;
    refreshSnapshot(false, 0);  // show what the last step did
    std::unique_lock<std::mutex> lock(pauseMutex);
    while (paused.load() && !cancelRequested()) {
      if (stepsAllowed.load() > 0) {
        --stepsAllowed;
        return;
      }
      pauseChanged.wait_for(lock, std::chrono::milliseconds(20));
    }
  }

  // A try whose growth has ended: its model, figures and measurement against the input.
  void measure(Try& t) {
    t.model = modelOf(*t.grower);
    t.stats = t.grower->stats();
    t.repairs = t.grower->repairs();
    t.metrics = measureModel(t.model, session.mesh(), session.b0);
    t.measured = true;
  }

  void growInBackground(int k) {
    Try& t = tries[k];
    bool ended = false;
    try {
      if (!t.grower) {  // (a resumed try was made and replayed by start())
        Observer* watcher = options.tryObserver ? options.tryObserver(k) : nullptr;  // e.g. a trace per try
        t.grower = std::make_unique<Grower>(*session.surface, t.options, watcher);
        t.grower->recordSteps(t.log.get());
      }
      if (tries.size() > 1) t.grower->followThreads(&threadsPerTry);
      RunLimits l = options.limits;
      l.cancel = &cancel;
      t.grower->run(l);
      tryEnded();
      ended = true;
      measure(t);
    } catch (...) {
      if (!ended) tryEnded();
      t.error = std::current_exception();
    }
    t.grower.reset();  // frees its caches early
  }
};


namespace {

// Forwards every event of the observed try to the caller's observer (keep in step with Observer), refreshes the snapshot at the
// consistent states where the grower polls for cancellation, and merges the cancel sources.
class Relay final : public Observer {
public:
  explicit Relay(Growth::Impl& g) : g_(g) {}
  bool wantsCandidates() const override { return g_.user && g_.user->wantsCandidates(); }
  bool cancelRequested() override {
    // Polled between steps, where the model is consistent: the place to refresh the snapshot.
    g_.refreshSnapshot(false, g_.interval);
    g_.saveCheckpoint(false);
    g_.waitWhilePaused();
    const bool stop = g_.cancelRequested();
    if (stop) g_.cancel.store(true);  // the background tries stop too
    return stop;
  }
  void started(const StartEvent& e) override { if (g_.user) g_.user->started(e); }
  void segmentChosen(const SegmentEvent& e) override { if (g_.user) g_.user->segmentChosen(e); }
  void candidateTried(const CandidateEvent& e) override { if (g_.user) g_.user->candidateTried(e); }
  void fillCompleted(const CompletedFillEvent& e) override { if (g_.user) g_.user->fillCompleted(e); }
  void fillSearched(const SearchEvent& e) override { if (g_.user) g_.user->fillSearched(e); }
  void fillCommitted(const FillEvent& e) override { if (g_.user) g_.user->fillCommitted(e); }
  void deadlock(const DeadlockEvent& e) override { if (g_.user) g_.user->deadlock(e); }
  void repaired(const RepairEvent& e) override { if (g_.user) g_.user->repaired(e); }
  void repairRefused(const RepairRefusedEvent& e) override { if (g_.user) g_.user->repairRefused(e); }
  void trianglesMerged(const MergeEvent& e) override { if (g_.user) g_.user->trianglesMerged(e); }
  void nodeFinished(const FinishedEvent& e) override { if (g_.user) g_.user->nodeFinished(e); }
  void symmetryChain(const SymmetryEvent& e) override { if (g_.user) g_.user->symmetryChain(e); }
  void progress(const ProgressEvent& e) override { if (g_.user) g_.user->progress(e); }
  void finished(const ProgressEvent& e, const std::string& reason) override {
    if (g_.user) g_.user->finished(e, reason);
  }

private:
  Growth::Impl& g_;
};

}  // namespace

std::unique_ptr<Growth> Session::start(const RationalizeOptions& options, Observer* observer, bool liveSnapshot) {
  options.validate();
  if (!sameScale(options))
    throw OptionsError("the scale options (faces, scale, height, width, facesScale, facesExponent, facesSmoothness, "
                       "facesCalibration, allowRemesh, and with faces the engine parameters) differ from this "
                       "session's: prepare a new Session for another scale");
  if (!sameSymmetryRequest(options.symmetry, impl_->options.symmetry)) {
    // Another symmetry request moves the start (onto the new plane): like a new seed.
    impl_->requireIdle();
    impl_->options.symmetry = options.symmetry;
    impl_->applySeed();
  }
  auto impl = std::make_unique<Growth::Impl>(*impl_);
  Growth::Impl& g = *impl;
  g.t0 = std::chrono::steady_clock::now();
  g.options = options;
  g.options.seedVertex = impl_->options.seedVertex;
  g.options.seedPoint = impl_->options.seedPoint;
  if (impl_->repair) g.options.filledHoles = impl_->repair->filledHoles;  // patches of the repaired mesh
  g.user = observer;
  g.live = liveSnapshot;
  g.g = options.grow;
  g.g.b0World = impl_->b0;
  g.g.start = impl_->start;
  g.g.validate();

  // Tries: the same growth under different global node orientations (try 0: the given one). Growth
  // is chaotic — one early fill decides whether the front passes a feature or leaves a hole — so a
  // second orientation often recovers what the first lost. Each try is deterministic and the
  // choice compares exact figures, so the result does not depend on the thread count.
  const int n = options.tries;
  g.tries.resize(n);
  for (int k = 0; k < n; ++k) {
    GrowOptions& gk = g.tries[k].options;
    gk = g.g;
    // Symmetry mode: the lattice mirror on Σ, the tries turn only about Σ's normal.
    const int orientation = options.orientation + k;
    gk.rotation = impl_->symmetry ? impl_->symmetry->rotation(orientation) : tryRotation(orientation) * g.g.rotation;
    gk.symmetric = impl_->symmetry.has_value();
    if (n > 1) gk.threads = 1;  // the tries are the parallelism
  }
  g.relay = std::make_unique<Relay>(g);
  g.tries[0].grower = std::make_unique<Grower>(*impl_->surface, g.tries[0].options, g.relay.get());
  if (n > 1) {
    g.cores = g.g.threads > 0 ? g.g.threads : (int)std::max(1u, std::thread::hardware_concurrency());
    g.growingTries.store(n);
    g.threadsPerTry.store(std::max(1, g.cores / n));
    g.tries[0].grower->followThreads(&g.threadsPerTry);
  }

  // Checkpoints: every try records its steps; a resume replays each try's log (all of them here,
  // before any try grows on, so that a checkpoint of another run is refused up front).
  const CheckpointOptions& ck = options.checkpoint;
  if (!ck.path.empty() || !ck.resumeFrom.empty()) {
    g.identity.inputIdentity = ck.inputIdentity;
    g.identity.surface = meshFingerprint(impl_->mesh());
    g.identity.options = checkpointOptionsJson(g.options);
  }
  if (!ck.path.empty())
    for (auto& t : g.tries) t.log = std::make_unique<StepLog>();
  g.tries[0].grower->recordSteps(g.tries[0].log.get());
  if (!ck.resumeFrom.empty()) {
    const Checkpoint saved = Checkpoint::read(ck.resumeFrom);
    saved.requireSameRun(g.identity.inputIdentity, g.identity.surface, g.identity.options, ck.resumeFrom);
    if ((int)saved.tries.size() != n)
      throw InputError("checkpoint " + ck.resumeFrom + " is damaged (" + std::to_string(saved.tries.size()) +
                       " tries logged, the options ask for " + std::to_string(n) + ")");
    for (int k = 0; k < n; ++k) {
      Growth::Impl::Try& t = g.tries[k];
      if (k > 0) {
        Observer* watcher = options.tryObserver ? options.tryObserver(k) : nullptr;
        t.grower = std::make_unique<Grower>(*impl_->surface, t.options, watcher);
        t.grower->recordSteps(t.log.get());
      }
      try {
        t.grower->replay(saved.tries[k]);
      } catch (const InputError& e) {
        throw InputError("checkpoint " + ck.resumeFrom + ", try " + std::to_string(k) + ": " + e.what());
      }
    }
  }
  // Saved once now: an unwritable path fails before hours of growing, not after.
  g.saveCheckpoint(true);

  g.startEvent.tryIndex = 0;
  g.startEvent.tries = n;
  g.startEvent.b0World = impl_->b0;
  g.startEvent.transform = g.tries[0].grower->transform();
  g.startEvent.start = impl_->start;
  g.startEvent.seedVertex = impl_->seedKind == SeedKind::Vertex ? impl_->seedVertex : -1;
  if (observer) observer->started(g.startEvent);
  {
    GrowthSnapshot s;
    s.model = modelOf(*g.tries[0].grower);
    s.version = 0;
    std::lock_guard<std::mutex> lock(g.snapMutex);
    g.snap = std::move(s);
  }

  impl_->unfinishedGrowths.fetch_add(1);
  std::unique_ptr<Growth> growth(new Growth(std::move(impl)));
  // The other tries grow in the background from now on, on the cores the observed one leaves.
  if (n > 1) {
    const int cores = g.g.threads > 0 ? g.g.threads : (int)std::max(1u, std::thread::hardware_concurrency());
    const int workers = std::max(1, std::min(n - 1, cores - 1));
    auto next = std::make_shared<std::atomic<int>>(1);
    g.backgroundLeft.store(n - 1);
    for (int w = 0; w < workers; ++w)
      g.background.emplace_back([&g, next, n] {
        for (int k; (k = next->fetch_add(1)) < n;) {
          g.growInBackground(k);
          {
            std::lock_guard<std::mutex> lock(g.waitMutex);
            g.backgroundLeft.fetch_sub(1);
          }
          g.waitDone.notify_all();
        }
      });
  }
  return growth;
}

// ---------------------------------------------------------------------------------------------
Growth::Growth(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Growth::~Growth() {
  impl_->cancel.store(true);
  for (auto& t : impl_->background)
    if (t.joinable()) t.join();
  if (impl_->counted) impl_->session.unfinishedGrowths.fetch_sub(1);
}

bool Growth::step() {
  Impl& m = *impl_;
  if (m.finished || m.observedFailed) return false;
  bool more = false;
  try {
    more = m.observed().step();
  } catch (...) {
    if (m.tries.size() == 1) throw;
    m.tries[0].error = std::current_exception();
    m.observedFailed = true;
    m.observedTryEnded();
    return false;
  }
  m.refreshSnapshot(false, snapshotInterval);
  return more;
}

long Growth::step(long n) {
  long made = 0;
  while (made < n && step()) ++made;
  impl_->refreshSnapshot(true, 0);
  return made;
}

void Growth::run(const RunLimits& limits) {
  Impl& m = *impl_;
  if (m.finished || m.observedFailed) return;
  m.interval = snapshotInterval;
  m.externalCancel = limits.cancel;
  RunLimits l = limits;
  l.cancel = &m.cancel;
  if (m.cancelRequested()) m.cancel.store(true);
  try {
    m.observed().run(l);
  } catch (...) {
    m.externalCancel = nullptr;
    if (m.tries.size() == 1) throw;
    m.tries[0].error = std::current_exception();
    m.observedFailed = true;
    m.observedTryEnded();
    return;
  }
  m.externalCancel = nullptr;
  // The observed try is over (done, or stopped for good): the others may take its core.
  if (m.tries.size() > 1 && m.observed().stats().stopReason != StopReason::Running) m.observedTryEnded();
  m.refreshSnapshot(true, 0);
}

const RationalizeResult& Growth::finish() {
  Impl& m = *impl_;
  if (m.finished) return m.result;
  const StopReason why = m.observedFailed ? StopReason::Running : m.observed().stats().stopReason;
  if (!m.observedFailed && why != StopReason::TimeLimit && why != StopReason::Cancelled) run(m.options.limits);
  // The observed try is measured while the background tries may still grow (on the other cores).
  if (!m.observedFailed) m.measure(m.tries[0]);
  // Wait for the background tries; a cancel (Ctrl-C in the CLI) reaches them too.
  {
    std::unique_lock<std::mutex> lock(m.waitMutex);
    while (m.backgroundLeft.load() > 0) {
      m.waitDone.wait_for(lock, std::chrono::milliseconds(50));
      if (m.cancelRequested()) m.cancel.store(true);
      m.saveCheckpoint(false);
    }
  }
  for (auto& t : m.background) t.join();
  m.background.clear();
  m.saveCheckpoint(true);  // at the stop (done, a limit or a cancel): every try's whole log

  const int n = (int)m.tries.size();
  // A try that failed (e.g. no panel fits at the start in its orientation) is skipped; only when
  // every try failed is the first error reported.
  std::vector<TryRank> ranks;
  for (const Impl::Try& t : m.tries)
    ranks.push_back(t.error ? TryRank{false, false, 0.0}
                            : TryRank{true, facesWithinTolerance(m.options, (long)t.model.panels.size()),
                                      tryScore(t.metrics, t.stats.finishedInterior /
                                                              std::max(1.0, double(t.model.nodes.size())))});
  const int chosen = bestTry(ranks);
  if (chosen < 0) {
    m.finished = true;
    std::rethrow_exception(m.tries[0].error);
  }
  m.chosen = chosen;
  Impl::Try& best = m.tries[chosen];
  RationalizeResult& result = m.result;
  result.model = best.model;
  result.stats = best.stats;
  result.metrics = best.metrics;
  result.b0World = m.session.b0;
  result.facesCalibration = m.session.facesCalibration;
  result.chosenTry = chosen;
  // Holes of the input larger than a panel: left open where the model stays valid.
  nlohmann::json holesJson;
  if (!m.options.filledHoles.empty() && !m.session.symmetry) {
    const OpenHolesResult oh = openLargeHoles(result.model, m.session.mesh(), m.options.filledHoles, m.session.b0);
    if (oh.opened > 0) result.metrics = measureModel(result.model, oh.surfaceWithoutOpened, m.session.b0);
    holesJson = oh.toJson();
  }

  nlohmann::json triesJson = nlohmann::json::array();
  for (int k = 0; k < n; ++k)
    if (m.tries[k].error) {
      std::string what = "failed";
      try {
        std::rethrow_exception(m.tries[k].error);
      } catch (const std::exception& e) {
        what = e.what();
      } catch (...) {
      }
      triesJson.push_back({{"error", what}});
    } else {
      triesJson.push_back({{"faces", m.tries[k].model.panels.size()},
                           {"coverage", m.tries[k].metrics.coverage},
                           {"meanDistance", m.tries[k].metrics.meanDistance},
                           {"holes", m.tries[k].stats.finishedInterior},
                           {"score", ranks[k].score},
                           {"onTarget", ranks[k].onTarget}});
    }

  const ModelStatistics st = computeStatistics(result.model);
  nlohmann::json params = m.g.toJson();
  const nlohmann::json run = m.options.toJson();
  for (auto it = run.begin(); it != run.end(); ++it) params[it.key()] = it.value();
  params["rotation"] = nlohmann::json::array();
  const Eigen::Matrix3d& R = best.options.rotation;
  for (int r = 0; r < 3; ++r) params["rotation"].push_back({R(r, 0), R(r, 1), R(r, 2)});
  nlohmann::json repairs = nlohmann::json::array();
  for (const RepairRecord& r : best.repairs) repairs.push_back(r.toJson());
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
  rep["seconds"] = m.session.prepareSeconds + seconds(m.t0);
  rep["growSeconds"] = result.stats.seconds;
  rep["stopReason"] = stopReasonName(result.stats.stopReason);
  rep["b0World"] = m.session.b0;
  if (m.session.facesCalibration) rep["facesCalibration"] = m.session.facesCalibration->toJson(true);
  rep["surfaceArea"] = m.session.area;
  rep["surfaceCurvature"] = m.session.curvature;
  if (m.options.scaleFromFaces()) rep["facesLawShare"] = m.session.lawShare;
  rep["remeshed"] = m.session.surface->wasRemeshed();
  const SurfacePreparation& prep = m.session.surface->preparation();
  rep["surfacePreparation"] = {{"reason", prep.reason},
                               {"simplified", prep.simplified},
                               {"inputFaces", prep.inputFaces},
                               {"workingFaces", prep.workingFaces}};
  rep["start"] = {m.session.start.x(), m.session.start.y(), m.session.start.z()};
  rep["parameters"] = params;
  rep["error"] = result.metrics.toJson();
  rep["engine"] = result.stats.toJson();
  rep["chosenTry"] = chosen;
  rep["tries"] = triesJson;
  if (!holesJson.is_null()) rep["holes"] = holesJson;
  if (m.session.repair) m.session.repair->addToReport(rep);  // what the CLI's report says of its repairs
  if (m.session.symmetry) {
    rep["symmetry"] = m.session.symmetry->report(result.model, m.session.b0);
    result.model.extra["symmetry"] = rep["symmetry"];
  }
  // Provenance in the model file too (no timings there, so that files are reproducible).
  result.model.extra["parameters"] = params;
  result.model.extra["b0World"] = m.session.b0;
  if (m.session.facesCalibration) result.model.extra["facesCalibration"] = m.session.facesCalibration->toJson(false);

  m.finished = true;
  if (m.counted) {
    m.session.unfinishedGrowths.fetch_sub(1);
    m.counted = false;
  }
  return result;
}

bool Growth::done() const {
  const Impl& m = *impl_;
  return m.finished || m.observedFailed || m.tries[0].grower->done();
}
bool Growth::finished() const { return impl_->finished; }
void Growth::cancel() {
  impl_->cancel.store(true);
  impl_->pauseChanged.notify_all();
}
void Growth::pause() { impl_->paused.store(true); }
void Growth::resume() {
  impl_->paused.store(false);
  impl_->pauseChanged.notify_all();
}
bool Growth::paused() const { return impl_->paused.load(); }
void Growth::allowSteps(long n) {
  impl_->stepsAllowed.fetch_add(n);
  impl_->pauseChanged.notify_all();
}

GrowthSnapshot Growth::snapshot() const {
  std::lock_guard<std::mutex> lock(impl_->snapMutex);
  return impl_->snap;
}
long Growth::snapshotVersion() const { return impl_->snapVersion.load(); }

const Grower& Growth::grower() const { return *impl_->tries[0].grower; }
const GrowStats& Growth::stats() const { return impl_->tries[0].grower->stats(); }
const StartEvent& Growth::startEvent() const { return impl_->startEvent; }
int Growth::tries() const { return (int)impl_->tries.size(); }
int Growth::chosenTry() const { return impl_->chosen; }
const RationalizeResult& Growth::result() const {
  if (!impl_->finished) throw OptionsError("the growth is not finished: call finish() first");
  return impl_->result;
}
const nlohmann::json& Growth::report() const { return result().report; }
void Growth::addFacesCorrection(const FacesCorrection& c) {
  if (!impl_->finished) throw OptionsError("the growth is not finished: call finish() first");
  zome::addFacesCorrection(impl_->result, c);
}

}  // namespace zome
