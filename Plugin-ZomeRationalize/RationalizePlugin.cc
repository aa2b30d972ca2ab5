#include "RationalizePlugin.hh"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMouseEvent>
#include <QCoreApplication>
#include <QImage>
#include <QTabWidget>
#include <QTreeWidget>

#include "DebuggerWidget.hh"
#include "InspectorWidget.hh"
#include "RationalizeToolbox.hh"
#include "studio/common/EngineBridge.hh"
#include "studio/common/Job.hh"
#include "studio/common/ObjectTypes.hh"
#include "studio/common/PluginFunctions.hh"
#include "studio/common/ViewerProxy.hh"
#include "zome/check.hpp"
#include "zome/error.hpp"
#include "zome/io/model_json.hpp"
#include "zome/metrics.hpp"
#include "zome/observer_fan.hpp"
#include "zome/parameters.hpp"
#include "zome/session.hpp"
#include "zome/trace.hpp"

namespace {

const char* kSeedMode = "seed";
const QString kFront = QStringLiteral("rationalize/front");
const QString kSegment = QStringLiteral("rationalize/segment");
const QString kSeed = QStringLiteral("rationalize/seed");
const QString kGhost = QStringLiteral("rationalize/ghost");          // the selected candidate + what it hit
const QString kFillPanels = QStringLiteral("rationalize/fill");      // the selected fill's panels
const QString kInspected = QStringLiteral("rationalize/inspected");  // the selected repair / refusal / hole

// A blue → white → red ramp for colour maps, t in [0, 1].
studio::Rgba ramp(double t) {
  t = std::clamp(std::isfinite(t) ? t : 1.0, 0.0, 1.0);
  if (t < 0.5) return {float(2 * t), float(2 * t), 1.0f, 1.0f};
  return {1.0f, float(2 - 2 * t), float(2 - 2 * t), 1.0f};
}

std::vector<studio::Rgba> colourMap(const std::vector<double>& values, double hi) {
  std::vector<studio::Rgba> c;
  c.reserve(values.size());
  for (double v : values) c.push_back(ramp(hi > 0 ? v / hi : 0));
  return c;
}

// G rises like a logarithm away from the seed (it is harmonic with a point-like source), so a
// linear ramp is red almost everywhere: colour by rank instead, i.e. by arrival order, the order
// in which the front reaches the surface.
std::vector<studio::Rgba> rankColourMap(const std::vector<double>& values) {
  std::vector<size_t> order(values.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return values[a] < values[b]; });
  std::vector<studio::Rgba> c(values.size());
  const double n = values.size() > 1 ? double(values.size() - 1) : 1.0;
  for (size_t r = 0; r < order.size(); ++r) c[order[r]] = ramp(r / n);
  return c;
}

}  // namespace

struct RationalizePlugin::SurfaceState {
  std::shared_ptr<zome::Session> session;
  long seed = -1;  // -1: the harmonic centre
};

struct RationalizePlugin::Run {
  int surfaceId = -1;
  std::shared_ptr<zome::Session> session;  // declared first: destroyed after the growth
  std::vector<std::unique_ptr<zome::TraceRecorder>> traces;  // one per try when tracing ...
  std::unique_ptr<zome::ObserverFan> fan;                    // ... try 0's beside the bridge
  std::unique_ptr<zome::Growth> growth;
  zome::RationalizeOptions options;  // what the growth was started with
  long shownVersion = -1;  // the snapshot version the model object shows
  double progress = 0;     // that snapshot's progress estimate (GrowthSnapshot::progress)
  // What the Debugger and Inspector tabs have of this run's trace (of try fedTry).
  int fedTry = -1;
  long fedFills = 0;
  size_t fedRepairs = 0;
  bool fedFinal = false;
};

namespace {

// The overlay shapes of trace records: corners are exact lattice points ([ax,bx,ay,by,az,bz]) the
// model transform takes to world coordinates; "where" entries are world points already.
void addLatticeShape(studio::Overlay& o, const nlohmann::json& corners, const zome::Transform& t, studio::Rgba fill,
                     studio::Rgba edge) {
  std::vector<Eigen::Vector3d> w;
  for (const zome::GVec3& c : zome::panelFromJson(corners)) w.push_back(t.apply(c));
  if (w.size() == 1) o.points.push_back({w[0], 12, edge});
  for (size_t i = 0; w.size() > 1 && i < w.size(); ++i) {
    if (w.size() == 2 && i == 1) break;  // a strut: one segment
    o.segments.push_back({w[i], w[(i + 1) % w.size()], 3, edge});
  }
  if (w.size() >= 3) o.polygons.push_back({w, fill});
}

bool worldPoint(const nlohmann::json& p, Eigen::Vector3d* out) {
  if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number()) return false;
  *out = Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
  return true;
}

}  // namespace

RationalizePlugin::RationalizePlugin() {
  options_.tries = (int)zome::parameter("tries").defaultValue();
  refresh_.setInterval(50);  // the live view refreshes at 15-20 Hz: see refreshLive
  connect(&refresh_, &QTimer::timeout, this, &RationalizePlugin::refreshLive);
}

RationalizePlugin::~RationalizePlugin() {
  if (live_) live_->cancel();
  runs_.clear();
  surfaces_.clear();
}

void RationalizePlugin::initializePlugin() {
  bridge_ = new studio::EngineBridge(this);
  connect(bridge_, &studio::EngineBridge::segmentChosenEvent, this, [this](zome::SegmentEvent e) {
    lastSegment_ = std::move(e);
    haveSegment_ = true;
  });
}

void RationalizePlugin::pluginsInitialized() {
  toolbox_ = new RationalizeToolbox();
  toolbox_->showOptions(options_);
  connect(toolbox_, &RationalizeToolbox::parameterChanged, this, [this](QString n, double v) { setParameter(n, v); });
  connect(toolbox_, &RationalizeToolbox::scaleChanged, this, [this](QString kind, double v) {
    if (kind == "faces") setFaces((int)std::lround(v));
    else if (kind == "scale") setScale(v);
    else if (kind == "height") setHeight(v);
    else setWidth(v);
  });
  connect(toolbox_, &RationalizeToolbox::pickSeedRequested, this, [](bool on) {
    PluginFunctions::setActionMode(on ? studio::ActionMode::Picking : studio::ActionMode::Move);
    if (on) PluginFunctions::setPickMode(kSeedMode);
  });
  connect(toolbox_, &RationalizeToolbox::centreSeedRequested, this, [this] { setSeedCentre(currentSurface()); });
  connect(toolbox_, &RationalizeToolbox::showFieldToggled, this, [this](bool on) {
    if (on) {
      showField(currentSurface());
    } else if (auto* s = PluginFunctions::surface(currentSurface())) {
      s->vertexColors.clear();
      emit updatedObject(s->id());
    }
  });
  connect(toolbox_, &RationalizeToolbox::showDistanceToggled, this, [this](bool on) {
    if (on) {
      showDistance(latestModel());
    } else if (auto* s = PluginFunctions::surface(currentSurface())) {
      s->vertexColors.clear();
      emit updatedObject(s->id());
    }
  });
  connect(toolbox_, &RationalizeToolbox::growRequested, this, [this] { grow(currentSurface()); });
  connect(toolbox_, &RationalizeToolbox::pauseRequested, this, [this] { pause(); });
  connect(toolbox_, &RationalizeToolbox::resumeRequested, this, [this] { resume(); });
  connect(toolbox_, &RationalizeToolbox::stepRequested, this, [this](int n) {
    // While a live growth is paused a Step lets n steps through; otherwise it steps the latest
    // unfinished growth (started if there is none).
    if (live_) {
      live_->allowSteps(n);
      return;
    }
    int model = latestModel();
    Run* r = run(model);
    if (!r || r->growth->finished()) model = start(currentSurface());
    if (model > 0) step(model, n);
  });
  connect(toolbox_, &RationalizeToolbox::cancelRequested, this, [this] { cancel(); });
  connect(toolbox_, &RationalizeToolbox::resetRequested, this, [this] { reset(); });
  connect(toolbox_, &RationalizeToolbox::exportRequested, this, [this] {
    const int model = latestModel();
    if (model < 0) return fail("export: no grown model");
    const QString path = QFileDialog::getSaveFileName(toolbox_, "Export the Zome model", QString(),
                                                      "vZome (*.vZome);;Parts list (*.csv);;Zome model (*.zome.json)");
    if (!path.isEmpty()) exportModel(model, path);
  });
  connect(toolbox_, &RationalizeToolbox::traceToggled, this, [this](bool on) { setTrace(on); });

  // Debugger and Inspector: fed the trace records of the model shown (docs/studio.md).
  debugger_ = new DebuggerWidget();
  inspector_ = new InspectorWidget();
  connect(debugger_, &DebuggerWidget::candidateSelected, this, &RationalizePlugin::showCandidate);
  connect(debugger_, &DebuggerWidget::fillSelected, this, [this](long k) { showFillPanels(k); });
  connect(debugger_, &DebuggerWidget::rewindRequested, this, [this](long k) { rewindTo((int)k); });
  connect(inspector_, &InspectorWidget::repairSelected, this, &RationalizePlugin::showInspected);
  connect(inspector_, &InspectorWidget::refusedSelected, this, &RationalizePlugin::showInspected);
  connect(inspector_, &InspectorWidget::holeSelected, this, &RationalizePlugin::showInspected);
  auto* tabs = new QTabWidget();
  tabs_ = tabs;
  tabs->setObjectName("rationalizeTabs");
  tabs->addTab(toolbox_, "Grow");
  tabs->addTab(debugger_, "Debugger");
  tabs->addTab(inspector_, "Inspector");
  emit addToolbox(QStringLiteral("Rationalize"), tabs);
  // The host has put the tabs in its window by now (a direct connection); the host's window may
  // also be made later (it takes the toolboxes registered before it): then the first show does it.
  toolbox_->attachShortcuts(tabs->window());
  tabs->installEventFilter(this);
  emit addPickMode(kSeedMode);

  // Every script slot, described with the parameter table's words.
  auto describe = [this](const char* slot, const QString& text, QStringList params = {}, QStringList descr = {}) {
    emit setSlotDescription(QString::fromLatin1(slot), text, params, descr);
  };
  QString names;
  for (const zome::Parameter& p : zome::parameters()) names += QString("%1%2").arg(names.isEmpty() ? "" : ", ", p.name);
  describe("setParameter(QString,double)", "Set an engine or run parameter by name (" + names + ")",
           {"name", "value"}, {"parameter name", "value within the parameter's range"});
  describe("parameter(QString)", "Current value of a parameter (NaN for an unknown name)", {"name"}, {"parameter name"});
  describe("setFaces(int)", QString::fromStdString(zome::parameter("faces").describe()), {"faces"}, {"panel count"});
  describe("setScale(double)", QString::fromStdString(zome::parameter("scale").describe()), {"b0"}, {"world length"});
  describe("setHeight(double)", QString::fromStdString(zome::parameter("heightMetres").describe()), {"metres"},
           {"real height in metres"});
  describe("setWidth(double)", QString::fromStdString(zome::parameter("widthMetres").describe()), {"metres"},
           {"real width in metres"});
  describe("setSeedVertex(int,int)", "Seed the growth at a vertex of the ORIGINAL surface (as zome rationalize --seed-vertex)",
           {"surfaceId", "vertex"}, {"surface object id", "vertex index of the input file"});
  describe("seedVertex(int)", "The chosen seed vertex, -1 for the harmonic centre", {"surfaceId"}, {"surface object id"});
  describe("harmonicCentreVertex(int)", "The ORIGINAL vertex nearest the harmonic centre (the default seed)",
           {"surfaceId"}, {"surface object id"});
  describe("pickSeedAt(int,int)", "Seed at the ORIGINAL vertex under a viewer pixel (what a click in pick mode seed does)",
           {"x", "y"}, {"pixel column", "pixel row"});
  describe("setSeedCentre(int)", "Seed at the harmonic centre (the default)", {"surfaceId"}, {"surface object id"});
  describe("showField(int)", "Colour the surface by the harmonic field G of its seed (by arrival order)", {"surfaceId"},
           {"surface object id"});
  describe("grow(int)", "Grow a model over the surface with the current parameters; returns the model id (-1 on failure)",
           {"surfaceId"}, {"surface object id"});
  describe("start(int)", "Prepare an empty growth over the surface; returns the model id", {"surfaceId"},
           {"surface object id"});
  describe("step(int,int)", "Make n growth steps (segment fills attempted); returns the fills committed by them",
           {"modelId", "n"}, {"model object id from start()", "number of steps"});
  describe("finish(int)", "Grow to the end, wait for the other tries and keep the best", {"modelId"},
           {"model object id"});
  describe("pause()", "Pause the live growth (false when none runs)");
  describe("resume()", "Resume the live growth (false when none runs)");
  describe("cancel()", "Stop the live growth at a valid partial model (false when none runs)");
  describe("reset()", "Stop the live growth and forget unfinished growths and overlays");
  describe("report(int)", "The JSON text zome rationalize --report writes for this model", {"modelId"},
           {"model object id"});
  describe("setTrace(bool)", "Record the search trace of the next growths (as zome rationalize --trace; slower)",
           {"on"}, {"true to record"});
  describe("fillTrace(int,int)", "The trace record of fill k (one JSON line of zome rationalize --trace)",
           {"modelId", "k"}, {"model object id", "fill (grow step) index"});
  describe("rewindTo(int)", "Replay the debugged model's growth to the end of fill k (a new model); returns its id",
           {"k"}, {"fill (grow step) index"});
  describe("inspectorCount(QString)", "Rows of an Inspector group of the debugged model", {"group"},
           {"repairs, refused or holes"});
  describe("inspectRepair(int)", "Select repair k in the Inspector (ghosts its removed panels, highlights the refilled ones); returns its trace record",
           {"k"}, {"row of the repairs group"});
  describe("inspectCandidate(int,int)", "Select fill k in the Debugger's history, then candidate id in its search tree (ghosts the candidate and what it hit); returns the candidate's trace record",
           {"k", "id"}, {"fill (grow step) index", "candidate id in that fill's record"});
  describe("saveTabImage(QString,QString,int,int)", "Save a picture of a Rationalize tab (Grow, Debugger, Inspector) as PNG",
           {"tab", "path", "width", "height"}, {"tab name", "output .png", "pixels", "pixels"});
  describe("debugModel()", "The model the Debugger and Inspector tabs show (-1 before a traced growth)");
  describe("modelJson(int)", "The model as .zome.json text", {"modelId"}, {"model object id"});
  describe("chosenTry(int)", "Which try won (0 = the one shown live)", {"modelId"}, {"model object id"});
  describe("showDistance(int)", "Colour the model's surface by its distance to the model", {"modelId"},
           {"model object id"});
  describe("listSurfaces(QString)", "The surface files (.obj .off .ply .stl) of a folder, sorted", {"folder"},
           {"folder path"});
  describe("exportModel(int,QString)", "Save the model through the export plugins (.vZome, .csv, ...)",
           {"modelId", "path"}, {"model object id", "output file"});
}

bool RationalizePlugin::eventFilter(QObject* watched, QEvent* event) {
  auto* tabs = qobject_cast<QWidget*>(watched);
  if (event->type() == QEvent::ParentChange && toolbox_ && tabs && tabs->objectName() == "rationalizeTabs")
    toolbox_->attachShortcuts(tabs->window());
  return QObject::eventFilter(watched, event);
}

// ---------------------------------------------------------------------------------------------
void RationalizePlugin::fail(const QString& message) { emit log(LOGERR, "zomerationalize: " + message); }

RationalizePlugin::SurfaceState* RationalizePlugin::surfaceState(int surfaceId) {
  if (!PluginFunctions::surface(surfaceId)) {
    fail(QString("no surface with id %1").arg(surfaceId));
    return nullptr;
  }
  auto& s = surfaces_[surfaceId];
  if (!s) s = std::make_unique<SurfaceState>();
  return s.get();
}

RationalizePlugin::Run* RationalizePlugin::run(int modelId) {
  auto it = runs_.find(modelId);
  return it == runs_.end() ? nullptr : it->second.get();
}

int RationalizePlugin::currentSurface() {
  if (PluginFunctions::surface(currentSurface_)) return currentSurface_;
  const std::vector<int> ids = PluginFunctions::objectIds(DATA_SURFACE);
  return ids.empty() ? -1 : ids.back();
}

int RationalizePlugin::latestModel() { return runs_.empty() ? -1 : runs_.rbegin()->first; }

bool RationalizePlugin::runJob(const QString& description, const std::function<void(studio::Job&)>& work) {
  lastJobError_.clear();  // a refusal below must not leave the previous job's error as this one's
  if (job_) {
    fail("busy: " + job_->description() + " is still running");
    return false;
  }
  auto* job = new studio::Job(QString("zomerationalize-%1").arg(++jobCounter_), description, work, this);
  job->relayTo(this);
  job_ = job;
  bridge_->resetCancel();
  bridge_->setJob(job);
  const bool ok = job->waitForFinished();
  bridge_->setJob(nullptr);
  const QString error = job->errorText();
  const bool cancelled = job->state() == studio::Job::State::Cancelled;
  lastJobError_ = ok || cancelled ? QString() : error;
  job_ = nullptr;
  delete job;  // ended: its thread has returned (a deleteLater could outlive the job registry at exit)
  if (!ok && !cancelled) fail(description + ": " + error);
  return ok || cancelled;
}

void RationalizePlugin::finishUnfinished(const zome::Session* session) {
  // A session's seed cannot change under an unfinished growth: stop those (their partial models stay).
  for (auto& [id, r] : runs_)
    if (r->session.get() == session && !r->growth->finished()) {
      r->growth->cancel();
      try {
        r->growth->finish();
      } catch (const std::exception& e) {
        fail(QString("model %1: %2").arg(id).arg(e.what()));
      }
      showResult(id);
    }
}

std::shared_ptr<zome::Session> RationalizePlugin::prepare(int surfaceId) {
  SurfaceState* s = surfaceState(surfaceId);
  if (!s) return nullptr;
  options_.symmetry = PluginFunctions::surface(surfaceId)->symmetry;  // the surface's (Plugin-ZomeSymmetry)
  try {
    options_.validate();
  } catch (const std::exception& e) {
    fail(e.what());
    return nullptr;
  }
  // Another scale needs another session (the surface is prepared for b0); a new seed does not.
  if (!s->session || !s->session->sameScale(options_)) {
    const zome::TriMesh& mesh = PluginFunctions::surface(surfaceId)->mesh;
    std::shared_ptr<zome::Session> made;
    const zome::RationalizeOptions o = options_;
    if (!runJob("Preparing the surface", [&](studio::Job&) { made = std::make_shared<zome::Session>(mesh, o); }) ||
        !made)
      return nullptr;
    s->session = made;
  }
  zome::Session& session = *s->session;
  const bool sameSeed = s->seed < 0 ? session.seedKind() == zome::SeedKind::Centre : session.seedVertex() == s->seed;
  // Another symmetry request moves the start too (Session::start applies it to an idle session).
  if (!sameSeed || !zome::sameSymmetryRequest(options_.symmetry, session.options().symmetry))
    finishUnfinished(&session);
  if (!sameSeed) {
    try {
      if (s->seed < 0) session.setSeedCentre();
      else session.setSeedVertex(s->seed);
    } catch (const std::exception& e) {
      fail(e.what());
      return nullptr;
    }
  }
  showSeedMarkers(surfaceId);
  return s->session;
}

// ---------------------------------------------------------------------------------------------
bool RationalizePlugin::setParameter(QString name, double value) {
  try {
    zome::setParameter(options_, name.toStdString(), value);
  } catch (const std::exception& e) {
    fail(e.what());
    return false;
  }
  emit scriptInfo(QString("zomerationalize.setParameter(\"%1\", %2)").arg(name).arg(value));
  updateToolbox();
  return true;
}

double RationalizePlugin::parameter(QString name) {
  const zome::Parameter* p = zome::findParameter(name.toStdString());
  if (!p) {
    fail("unknown parameter '" + name + "' (known: " +
         QString::fromStdString(zome::parameterNames(zome::ParameterScope::Grow) + ", " +
                                zome::parameterNames(zome::ParameterScope::Run)) +
         ")");
    return std::numeric_limits<double>::quiet_NaN();
  }
  return p->get(options_);
}

namespace {
// One scale request at a time: the others go back to "not given".
bool setSize(zome::RationalizeOptions& o, const char* name, double value, std::string* error) {
  zome::RationalizeOptions t = o;
  t.faces = t.scale = t.heightMetres = t.widthMetres = 0;
  try {
    zome::parameter(name).check(value, name, /*allowZero=*/false);
    zome::setParameter(t, name, value);
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
  o = t;
  return true;
}
}  // namespace

bool RationalizePlugin::setFaces(int faces) {
  std::string error;
  if (!setSize(options_, "faces", faces, &error)) return fail(QString::fromStdString(error)), false;
  emit scriptInfo(QString("zomerationalize.setFaces(%1)").arg(faces));
  updateToolbox();
  return true;
}

bool RationalizePlugin::setScale(double b0) {
  std::string error;
  if (!setSize(options_, "scale", b0, &error)) return fail(QString::fromStdString(error)), false;
  emit scriptInfo(QString("zomerationalize.setScale(%1)").arg(b0));
  updateToolbox();
  return true;
}

bool RationalizePlugin::setHeight(double metres) {
  std::string error;
  if (!setSize(options_, "heightMetres", metres, &error)) return fail(QString::fromStdString(error)), false;
  emit scriptInfo(QString("zomerationalize.setHeight(%1)").arg(metres));
  updateToolbox();
  return true;
}

bool RationalizePlugin::setWidth(double metres) {
  std::string error;
  if (!setSize(options_, "widthMetres", metres, &error)) return fail(QString::fromStdString(error)), false;
  emit scriptInfo(QString("zomerationalize.setWidth(%1)").arg(metres));
  updateToolbox();
  return true;
}

// ---------------------------------------------------------------------------------------------
bool RationalizePlugin::setSeedVertex(int surfaceId, int vertex) {
  SurfaceState* s = surfaceState(surfaceId);
  if (!s) return false;
  const long n = (long)PluginFunctions::surface(surfaceId)->mesh.n_vertices();
  if (vertex < 0 || vertex >= n) {
    fail(QString("seed vertex %1 is out of range (the surface has %2 vertices)").arg(vertex).arg(n));
    return false;
  }
  s->seed = vertex;
  currentSurface_ = surfaceId;
  emit scriptInfo(QString("zomerationalize.setSeedVertex(%1, %2)").arg(surfaceId).arg(vertex));
  showSeedMarkers(surfaceId);
  if (toolbox_) toolbox_->setSeedText(QString("seed: vertex %1").arg(vertex));
  if (toolbox_ && toolbox_->fieldShown()) showField(surfaceId);
  return true;
}

int RationalizePlugin::seedVertex(int surfaceId) {
  SurfaceState* s = surfaceState(surfaceId);
  return s ? (int)s->seed : -1;
}

bool RationalizePlugin::setSeedCentre(int surfaceId) {
  SurfaceState* s = surfaceState(surfaceId);
  if (!s) return false;
  s->seed = -1;
  emit scriptInfo(QString("zomerationalize.setSeedCentre(%1)").arg(surfaceId));
  showSeedMarkers(surfaceId);
  if (toolbox_) toolbox_->setSeedText("seed: harmonic centre");
  return true;
}

int RationalizePlugin::harmonicCentreVertex(int surfaceId) {
  auto session = prepare(surfaceId);
  return session ? (int)session->harmonicCentreVertex() : -1;
}

bool RationalizePlugin::showField(int surfaceId) {
  auto session = prepare(surfaceId);
  if (!session) return false;
  std::vector<double> g;
  if (!runJob("Harmonic field", [&](studio::Job&) { g = session->field(); })) return false;
  auto* s = PluginFunctions::surface(surfaceId);
  s->vertexColors = rankColourMap(g);
  emit updatedObject(surfaceId);
  emit updateView();
  return true;
}

void RationalizePlugin::showSeedMarkers(int surfaceId) {
  auto* surface = PluginFunctions::surface(surfaceId);
  SurfaceState* s = surfaces_.count(surfaceId) ? surfaces_[surfaceId].get() : nullptr;
  if (!surface || !s) return;
  studio::Overlay& o = surface->overlays[kSeed];
  o.clear();
  if (s->session) o.points.push_back({s->session->harmonicCentre(), 9, {0.2f, 0.4f, 1.0f, 1.0f}});
  if (s->seed >= 0) {
    const auto p = surface->mesh.point(zome::TriMesh::VertexHandle((int)s->seed));
    o.points.push_back({Eigen::Vector3d(p[0], p[1], p[2]), 11, {1.0f, 0.15f, 0.1f, 1.0f}});
  } else if (s->session) {
    o.points.push_back({s->session->startPoint(), 11, {1.0f, 0.15f, 0.1f, 1.0f}});
  }
  emit updatedObject(surfaceId);
}

void RationalizePlugin::slotMouseEvent(QMouseEvent* event) {
  if (PluginFunctions::actionMode() != studio::ActionMode::Picking || PluginFunctions::pickMode() != kSeedMode) return;
  if (event->type() != QEvent::MouseButtonPress || event->button() != Qt::LeftButton) return;
  pickSeedAt(event->pos().x(), event->pos().y());
}

int RationalizePlugin::pickSeedAt(int x, int y) {
  const studio::PickResult hit = PluginFunctions::pick(QPoint(x, y));
  auto* surface = hit.hit() ? PluginFunctions::surface(hit.objectId) : nullptr;
  if (!surface) return -1;
  // The seed is a vertex of the ORIGINAL mesh: the picked vertex, or the one nearest the hit point.
  const long v = hit.kind == studio::PickKind::SurfaceVertex ? hit.index : zome::nearestVertex(surface->mesh, hit.worldPoint);
  if (v < 0 || !setSeedVertex(hit.objectId, (int)v)) return -1;
  return (int)v;
}

void RationalizePlugin::slotPickModeChanged(const std::string& mode) {
  if (toolbox_) toolbox_->setPicking(mode == kSeedMode && PluginFunctions::actionMode() == studio::ActionMode::Picking);
}

// ---------------------------------------------------------------------------------------------
int RationalizePlugin::start(int surfaceId) {
  auto session = prepare(surfaceId);
  if (!session) return -1;
  const int id = addRun(startRun(surfaceId, session, options_));
  if (id >= 0) emit scriptInfo(QString("zomerationalize.start(%1)").arg(surfaceId));
  return id;
}

int RationalizePlugin::addRun(std::unique_ptr<Run> r) {
  if (!r) return -1;
  zome::ZomeModel empty = r->growth->snapshot().model;
  const int surfaceId = r->surfaceId;
  const QString surfaceName = PluginFunctions::surface(surfaceId)->name;
  const int id = PluginFunctions::addZomeModel(std::move(empty), surfaceName + " (Zome)", surfaceId);
  runs_[id] = std::move(r);
  currentSurface_ = surfaceId;
  return id;
}

std::unique_ptr<RationalizePlugin::Run> RationalizePlugin::startRun(int surfaceId,
                                                                    std::shared_ptr<zome::Session> session,
                                                                    zome::RationalizeOptions o) {
  auto r = std::make_unique<Run>();
  r->surfaceId = surfaceId;
  r->session = session;
  r->options = o;
  zome::Observer* observer = bridge_;
  if (trace_) {
    for (int k = 0; k < o.tries; ++k) r->traces.push_back(std::make_unique<zome::TraceRecorder>(nullptr, true));
    r->fan = std::make_unique<zome::ObserverFan>(std::vector<zome::Observer*>{bridge_, r->traces[0].get()});
    observer = r->fan.get();
    Run* raw = r.get();
    o.tryObserver = [raw](int k) -> zome::Observer* { return raw->traces[k].get(); };
  }
  try {
    r->growth = session->start(o, observer);
  } catch (const std::exception& e) {
    fail(e.what());
    return nullptr;
  }
  return r;
}

int RationalizePlugin::step(int modelId, int n) {
  Run* r = run(modelId);
  if (!r) return fail(QString("no growth with model id %1 (use start())").arg(modelId)), -1;
  if (r->growth->finished()) return 0;
  const long before = r->growth->stats().fills;
  zome::Growth* g = r->growth.get();
  haveSegment_ = false;
  if (!runJob(QString("Step %1").arg(n), [g, n](studio::Job&) { g->step((long)n); })) return -1;
  showSnapshot(*r);
  feedDebugger(modelId);
  emit scriptInfo(QString("zomerationalize.step(%1, %2)").arg(modelId).arg(n));
  return (int)(r->growth->stats().fills - before);
}

bool RationalizePlugin::finish(int modelId) {
  Run* r = run(modelId);
  if (!r) return fail(QString("no growth with model id %1").arg(modelId)), false;
  if (!growLive(modelId)) return false;
  // `faces` whose count missed: grown again at a corrected b0, live too, and the closest count
  // kept (libzome decides, as in `zome rationalize`: faces_correction.hpp).
  // Every later growth's options derive from the first run's (its time limit, its checkpoint).
  const zome::RationalizeOptions options = r->options;
  zome::FacesCorrection c = zome::startFacesCorrection(options, r->growth->result());
  std::unique_ptr<Run> keptRun;  // while a further run grows in runs_[modelId], the best so far
  bool grewAgain = false;
  for (;;) {
    Run* last = run(modelId);
    std::shared_ptr<zome::Session> again;
    std::optional<zome::RationalizeOptions> o;
    if (zome::nextFacesB0(options, c) &&
        runJob("Preparing the surface at the corrected scale",
               [&](studio::Job&) { again = last->session->facesCorrection(c, options); }) &&
        again)
      o = zome::facesCorrectionOptions(options, c, again->b0World());
    std::unique_ptr<Run> next = o ? startRun(last->surfaceId, again, *o) : nullptr;
    if (!next) break;
    emit log(LOGINFO, QString("zomerationalize: %1 faces of %2 asked: growing again at b0 = %3")
                          .arg(last->growth->result().model.panels.size())
                          .arg(o->targetFaces())
                          .arg(again->b0World()));
    std::unique_ptr<Run> previous = std::move(runs_[modelId]);
    if (!keptRun) keptRun = std::move(previous);  // else the previous run was not the best: dropped
    runs_[modelId] = std::move(next);
    grewAgain = true;
    if (!growLive(modelId)) {  // it could not grow (e.g. no panel fits at its start): the best whole run stays
      if (!lastJobError_.isEmpty()) c.addFailure(again->b0World(), lastJobError_.toStdString());
      break;
    }
    if (c.add(run(modelId)->growth->result())) keptRun.reset();  // the new run is the best so far
  }
  if (keptRun) runs_[modelId] = std::move(keptRun);
  if (c.growths.size() > 1) run(modelId)->growth->addFacesCorrection(c);
  if (grewAgain) {
    // The kept run shows and feeds the Debugger afresh (another one's frames and trace were last).
    run(modelId)->shownVersion = -1;
    run(modelId)->fedTry = -1;
  }
  showResult(modelId);
  emit scriptInfo(QString("zomerationalize.finish(%1)").arg(modelId));
  return true;
}

bool RationalizePlugin::growLive(int modelId) {
  Run* r = run(modelId);
  zome::Growth* g = r->growth.get();
  live_ = g;
  liveModel_ = modelId;
  refresh_.start();
  if (studio::ViewerProxy* v = PluginFunctions::viewer()) v->setLiveAnimation(true);
  updateToolbox();
  const bool ok = runJob("Growing", [g](studio::Job& job) {
    // Job progress: committed fills of the observed try, read by the host's status bar.
    (void)job;
    g->finish();
  });
  refresh_.stop();
  if (studio::ViewerProxy* v = PluginFunctions::viewer()) v->setLiveAnimation(false);
  live_ = nullptr;
  liveModel_ = -1;
  updateToolbox();
  return ok && g->finished();
}

int RationalizePlugin::grow(int surfaceId) {
  const int id = start(surfaceId);
  if (id < 0) return -1;
  if (!finish(id)) return -1;
  emit scriptInfo(QString("zomerationalize.grow(%1)").arg(surfaceId));
  return id;
}

bool RationalizePlugin::pause() {
  if (!live_) return false;
  live_->pause();
  updateToolbox();
  return true;
}

bool RationalizePlugin::resume() {
  if (!live_) return false;
  live_->resume();
  updateToolbox();
  return true;
}

bool RationalizePlugin::cancel() {
  if (!live_) return false;
  live_->cancel();
  return true;
}

bool RationalizePlugin::reset() {
  if (live_) live_->cancel();
  for (auto& [id, s] : surfaces_)
    if (s->session) finishUnfinished(s->session.get());
  for (int id : PluginFunctions::objectIds(DATA_ALL))
    if (auto* o = PluginFunctions::getObject(id)) {
      for (const QString& name : {kFront, kSegment, kGhost, kFillPanels, kInspected}) o->overlays.erase(name);
      emit updatedObject(id);
    }
  emit updateView();
  return true;
}

void RationalizePlugin::canceledJob(QString jobId) {
  if (job_ && job_->id() == jobId) {
    job_->cancel();
    if (live_) live_->cancel();
  }
}

// ---------------------------------------------------------------------------------------------
void RationalizePlugin::refreshLive() {
  Run* r = run(liveModel_);
  if (!r || !live_) return;
  // As often as the viewer draws cheaply: on software GL a refresh's frame costs 15-20 ms of CPU
  // that the growth would otherwise have.
  if (studio::ViewerProxy* v = PluginFunctions::viewer()) {
    const int interval = v->liveRefreshIntervalMs();
    if (interval != refresh_.interval()) refresh_.setInterval(interval);
  }
  showSnapshot(*r);
  feedDebugger(liveModel_);
  // The status bar's bar: the engine's estimate (panel area over surface area), in per mille; a
  // bar with a range repaints only when its value changes, a busy one 60 times a second.
  if (job_) job_->setProgress(int(std::lround(999 * r->progress)), 1000);
}

void RationalizePlugin::showSnapshot(Run& r) {
  int id = -1;
  for (auto& [k, v] : runs_)
    if (v.get() == &r) id = k;
  auto* object = PluginFunctions::zomeModel(id);
  if (!object) return;
  const zome::GrowthSnapshot snap = r.growth->snapshot();
  if (snap.version == r.shownVersion) return;
  r.shownVersion = snap.version;
  r.progress = snap.progress;
  object->model = snap.model;
  // The front (yellow) and the segment being filled (orange, its first strut thick: the active strut).
  const zome::Transform& t = snap.model.transform;
  studio::Overlay& front = object->overlays[kFront];
  front.clear();
  for (size_t i = 0; i < snap.front.size(); ++i)
    front.segments.push_back(
        {t.apply(snap.front[i]), t.apply(snap.front[(i + 1) % snap.front.size()]), 2, {1.0f, 0.85f, 0.1f, 1.0f}});
  studio::Overlay& seg = object->overlays[kSegment];
  seg.clear();
  if (haveSegment_ && !snap.done) {
    const auto& p = lastSegment_.positions;
    for (size_t i = 0; i + 1 < p.size(); ++i)
      seg.segments.push_back({t.apply(p[i]), t.apply(p[i + 1]), i == 0 ? 6.0f : 3.0f, {1.0f, 0.45f, 0.0f, 1.0f}});
  }
  if (toolbox_)
    toolbox_->setStatus(QString("%1: %2 faces, %3 fills, front %4, fixes %5")
                            .arg(live_ && live_->paused() ? "paused" : (snap.done ? "done" : "growing"))
                            .arg(snap.model.panels.size())
                            .arg(snap.stats.fills)
                            .arg(snap.front.size())
                            .arg(snap.stats.repairs));
  emit updatedObject(id);
  emit updateView();
}

void RationalizePlugin::showResult(int modelId) {
  Run* r = run(modelId);
  auto* object = PluginFunctions::zomeModel(modelId);
  if (!r || !object || !r->growth->finished()) return;
  const zome::RationalizeResult& res = r->growth->result();
  object->model = res.model;
  object->overlays.erase(kFront);
  object->overlays.erase(kSegment);
  const nlohmann::json& rep = res.report;
  QString figures =
      QString("%1 faces (%2 triangles, %3 quads, quad:tri %4), coverage %5 %, mean distance %6 b0, "
              "sheets %7, %8 fixes, %12 hole nodes, stop: %9; try %10 of %11 won")
          .arg(rep["faces"].get<long>())
          .arg(rep["triangles"].get<int>())
          .arg(rep["quads"].get<int>())
          .arg(rep["quadToTri"].get<double>(), 0, 'f', 2)
          .arg(100 * res.metrics.coverage, 0, 'f', 1)
          .arg(res.metrics.meanDistance, 0, 'f', 3)
          .arg(res.metrics.sheets, 0, 'f', 2)
          .arg(rep["fixes"].get<int>())
          .arg(QString(zome::stopReasonName(res.stats.stopReason)))
          .arg(res.chosenTry)
          .arg(r->growth->tries())
          .arg(res.stats.openHoles);  // the model's holes: front nodes away from the rim (GrowStats::openHoles)
  if (const auto& c = res.facesCorrection) figures += "; " + QString::fromStdString(c->summary());
  // In symmetry mode the stats are the half's: its pairs are in the model twice, and the pairs
  // across the plane once.
  const int pairsMerged = res.stats.trianglesMerged * (rep.contains("symmetry") ? 2 : 1) +
                          res.stats.trianglesMergedAcrossPlane;
  if (pairsMerged > 0) figures += QString("; %1 triangle pairs made quads").arg(pairsMerged);
  const zome::GrowStats::Improvement& im = res.stats.improvement;
  if (im.attempts > 0)
    figures += QString("; local improvement kept %1 of %2 attempts, holes %3 → %4, panel cost %5 → %6")
                   .arg(im.kept)
                   .arg(im.attempts)
                   .arg(im.holesBefore)
                   .arg(im.holesAfter)
                   .arg(im.costBefore, 0, 'f', 3)
                   .arg(im.costAfter, 0, 'f', 3);
  if (toolbox_) {
    toolbox_->setFigures(figures);
    toolbox_->setStatus("done");
  }
  emit log(LOGINFO, "zomerationalize: " + figures);
  feedDebugger(modelId);
  emit updatedObject(modelId);
  emit updateView();
  if (toolbox_ && toolbox_->distanceShown()) showDistance(modelId);
}

QString RationalizePlugin::report(int modelId) {
  Run* r = run(modelId);
  if (!r || !r->growth->finished()) return fail(QString("model %1 has no finished growth").arg(modelId)), QString();
  nlohmann::json rep = r->growth->result().report;
  rep["check"] = zome::checkModel(r->growth->result().model).toJson();  // as `zome rationalize --report`
  return QString::fromStdString(rep.dump(2));
}

bool RationalizePlugin::setTrace(bool on) {
  trace_ = on;
  if (toolbox_) toolbox_->setTraceChecked(on);
  emit scriptInfo(QString("zomerationalize.setTrace(%1)").arg(on ? "true" : "false"));
  return true;
}

QString RationalizePlugin::fillTrace(int modelId, int k) {
  Run* r = run(modelId);
  if (!r) return fail(QString("no growth with model id %1").arg(modelId)), QString();
  if (r->traces.empty())
    return fail(QString("model %1 was grown without a trace: call zomerationalize.setTrace(true) first").arg(modelId)),
           QString();
  // The trace of the model shown: the winning try's once finished, the observed one's before.
  const int t = r->growth->finished() ? r->growth->chosenTry() : 0;
  const nlohmann::json rec = r->traces[t]->record(k);
  if (rec.is_null()) return fail(QString("model %1 has no fill %2 (it has %3)").arg(modelId).arg(k).arg(r->traces[t]->fillCount())), QString();
  return QString::fromStdString(rec.dump());
}

QString RationalizePlugin::modelJson(int modelId) {
  auto* object = PluginFunctions::zomeModel(modelId);
  if (!object) return fail(QString("no Zome model with id %1").arg(modelId)), QString();
  return QString::fromStdString(zome::io::modelToText(object->model));
}

int RationalizePlugin::chosenTry(int modelId) {
  Run* r = run(modelId);
  return r && r->growth->finished() ? r->growth->chosenTry() : -1;
}

bool RationalizePlugin::showDistance(int modelId) {
  auto* object = PluginFunctions::zomeModel(modelId);
  Run* r = run(modelId);
  auto* surface = object ? PluginFunctions::surface(object->sourceSurfaceId) : nullptr;
  if (!object || !surface) return fail(QString("model %1 has no source surface").arg(modelId)), false;
  std::vector<double> d;
  const zome::ZomeModel model = object->model;
  const zome::TriMesh& mesh = surface->mesh;
  if (!runJob("Distance to the model", [&](studio::Job&) { d = zome::surfaceToModelDistances(mesh, model); }))
    return false;
  // Red at half a b0 or more: where the model leaves the surface uncovered.
  const double b0 = r ? r->session->b0World() : 1.0;
  surface->vertexColors = colourMap(d, 0.5 * b0);
  emit updatedObject(surface->id());
  emit updateView();
  return true;
}

bool RationalizePlugin::exportModel(int modelId, QString path) {
  if (!PluginFunctions::zomeModel(modelId)) return fail(QString("no Zome model with id %1").arg(modelId)), false;
  // The host saves through the file plugin whose filters match the extension (Plugin-ZomeExport).
  emit save(modelId, path);
  emit scriptInfo(QString("zomerationalize.exportModel(%1, \"%2\")").arg(modelId).arg(path));
  return QFileInfo::exists(path);
}

QStringList RationalizePlugin::listSurfaces(QString folder) {
  QDir dir(folder);
  if (!dir.exists()) return fail("no folder " + folder), QStringList();
  QStringList files;
  for (const QString& f : dir.entryList({"*.obj", "*.off", "*.ply", "*.stl"}, QDir::Files, QDir::Name))
    files << dir.absoluteFilePath(f);
  return files;
}

void RationalizePlugin::objectDeleted(int id) {
  auto it = runs_.find(id);
  if (it != runs_.end()) {
    if (live_ == it->second->growth.get()) return;  // the job still drives it; the run ends with it
    runs_.erase(it);
  }
  surfaces_.erase(id);
}

void RationalizePlugin::slotAllCleared() {
  if (live_) live_->cancel();
  if (!live_) {
    runs_.clear();
    surfaces_.clear();
  }
}

void RationalizePlugin::updateToolbox() {
  if (!toolbox_) return;
  toolbox_->showOptions(options_);
  toolbox_->setGrowing(live_ != nullptr, live_ && live_->paused());
}

// ---------------------------------------------------------------------------------------------
// The Debugger and Inspector tabs. Records are copied from the run's TraceRecorder on the GUI
// thread (after a step, at each live refresh, at the end of a growth: never from the growth's
// threads, whose events reach the plugin queued through the EngineBridge); the overlays only copy
// corner coordinates out of the records.
void RationalizePlugin::feedDebugger(int modelId) {
  Run* r = run(modelId);
  if (!r || r->traces.empty() || !debugger_ || !inspector_) return;
  const bool done = r->growth->finished();
  // The trace of the model shown: the winning try's once finished, the observed one's before.
  const int t = done ? r->growth->chosenTry() : 0;
  if (modelId != debugModel_ || t != r->fedTry) {
    debugger_->clearHistory();
    inspector_->clear();
    r->fedTry = t;
    r->fedFills = 0;
    r->fedRepairs = 0;
    r->fedFinal = false;
    debugModel_ = modelId;
  }
  if (r->fedFinal) return;
  const zome::TraceRecorder& trace = *r->traces[t];
  // Until the growth has finished the last record is still open (its outcome is written when the
  // next step begins): leave it for later.
  const long complete = done ? trace.fillCount() : trace.fillCount() - 1;
  nlohmann::json last;
  for (; r->fedFills < complete; ++r->fedFills) {
    last = trace.record(r->fedFills);
    if (last.is_null()) break;
    debugger_->addToHistory(last);
    inspector_->addRecord(last);
  }
  if (!last.is_null()) debugger_->showFill(last);
  const std::vector<nlohmann::json> repairs = trace.repairs();
  for (; r->fedRepairs < repairs.size(); ++r->fedRepairs) inspector_->addRecord(repairs[r->fedRepairs]);
  if (done) {
    // Once finished every repair knows whether its refill succeeded: show the final records.
    inspector_->setRecords(trace.records());
    r->fedFinal = true;
  }
}

void RationalizePlugin::setDebugOverlay(const QString& name, const studio::Overlay& overlay) {
  auto* object = PluginFunctions::zomeModel(debugModel_);
  if (!object) return;
  object->overlays[name] = overlay;
  emit updatedObject(debugModel_);
  emit updateView();
}

void RationalizePlugin::showCandidate(const QString& candidateJson) {
  auto* object = PluginFunctions::zomeModel(debugModel_);
  if (!object) return;
  studio::Overlay o;
  try {
    const nlohmann::json c = nlohmann::json::parse(candidateJson.toStdString());
    const zome::Transform& t = object->model.transform;
    // The ghost: the candidate panel, translucent cyan; what it collided with, red.
    addLatticeShape(o, c.value("corners", nlohmann::json::array()), t, {0.2f, 0.9f, 1.0f, 0.45f},
                    {0.1f, 0.7f, 1.0f, 1.0f});
    const nlohmann::json hit = c.value("collidedWith", nlohmann::json());
    if (hit.is_object() && hit.contains("corners"))
      addLatticeShape(o, hit["corners"], t, {1.0f, 0.1f, 0.1f, 0.5f}, {1.0f, 0.1f, 0.1f, 1.0f});
  } catch (const std::exception& e) {
    return fail(QString("debugger: %1").arg(e.what()));
  }
  setDebugOverlay(kGhost, o);
}

void RationalizePlugin::showFillPanels(long k) {
  Run* r = run(debugModel_);
  auto* object = PluginFunctions::zomeModel(debugModel_);
  if (!r || !object || r->fedTry < 0) return;
  const nlohmann::json rec = r->traces[r->fedTry]->record(k);
  if (rec.is_null()) return fail(QString("debugger: model %1 has no fill %2").arg(debugModel_).arg(k));
  debugger_->showFill(rec);
  studio::Overlay o;
  try {
    for (const nlohmann::json& panel :
         rec.value("winner", nlohmann::json::object()).value("panels", nlohmann::json::array()))
      addLatticeShape(o, panel, object->model.transform, {0.2f, 1.0f, 0.3f, 0.5f}, {0.1f, 0.8f, 0.2f, 1.0f});
  } catch (const std::exception& e) {
    return fail(QString("debugger: %1").arg(e.what()));
  }
  setDebugOverlay(kFillPanels, o);
  object->overlays.erase(kGhost);  // the candidates shown now are fill k's
}

void RationalizePlugin::showInspected(const QString& entryJson) {
  auto* object = PluginFunctions::zomeModel(debugModel_);
  if (!object) return;
  studio::Overlay o;
  try {
    const nlohmann::json e = nlohmann::json::parse(entryJson.toStdString());
    // A repair: the region before (the panels it removed, ghosted in red) and after (the panels
    // that refilled its gap, green); every entry: its location, a magenta mark.
    for (const nlohmann::json& panel : e.value("removed", nlohmann::json::array()))
      addLatticeShape(o, panel, object->model.transform, {1.0f, 0.2f, 0.2f, 0.4f}, {1.0f, 0.2f, 0.2f, 1.0f});
    for (const nlohmann::json& panel : e.value("refilledPanels", nlohmann::json::array()))
      addLatticeShape(o, panel, object->model.transform, {0.2f, 1.0f, 0.3f, 0.5f}, {0.1f, 0.8f, 0.2f, 1.0f});
    Eigen::Vector3d where;
    if (worldPoint(e.value("where", nlohmann::json()), &where)) o.points.push_back({where, 14, {1.0f, 0.0f, 1.0f, 1.0f}});
  } catch (const std::exception& ex) {
    return fail(QString("inspector: %1").arg(ex.what()));
  }
  setDebugOverlay(kInspected, o);
}

int RationalizePlugin::inspectorCount(QString group) {
  if (!inspector_) return -1;
  QTreeWidgetItem* g = group == "repairs"   ? inspector_->repairsGroup()
                       : group == "refused" ? inspector_->refusedGroup()
                       : group == "holes"   ? inspector_->holesGroup()
                                            : nullptr;
  if (!g) return fail("inspectorCount: no group '" + group + "' (repairs, refused or holes)"), -1;
  return g->childCount();
}

QString RationalizePlugin::inspectRepair(int k) {
  if (!inspector_ || k < 0 || k >= inspector_->repairsGroup()->childCount())
    return fail(QString("inspectRepair: no repair %1 in the Inspector").arg(k)), QString();
  QString selected;
  auto c = connect(inspector_, &InspectorWidget::repairSelected, this, [&selected](const QString& j) { selected = j; });
  inspector_->view()->setCurrentItem(inspector_->repairsGroup()->child(k));
  disconnect(c);
  if (tabs_) tabs_->setCurrentWidget(inspector_);
  return selected;
}

QString RationalizePlugin::inspectCandidate(int k, int id) {
  if (!debugger_ || !debugger_->selectFill(k))
    return fail(QString("inspectCandidate: no fill %1 in the Debugger's history").arg(k)), QString();
  QString selected;
  auto c = connect(debugger_, &DebuggerWidget::candidateSelected, this, [&selected](const QString& j) { selected = j; });
  const bool found = debugger_->selectCandidate(id);
  disconnect(c);
  if (!found) return fail(QString("inspectCandidate: fill %1 has no candidate %2").arg(k).arg(id)), QString();
  if (tabs_) tabs_->setCurrentWidget(debugger_);
  return selected;
}

bool RationalizePlugin::saveTabImage(QString tab, QString path, int width, int height) {
  if (!tabs_) return false;
  int index = -1;
  for (int i = 0; i < tabs_->count(); ++i)
    if (tabs_->tabText(i) == tab) index = i;
  if (index < 0) return fail("saveTabImage: no tab '" + tab + "' (Grow, Debugger, Inspector)"), false;
  if (width <= 0 || height <= 0) return fail("saveTabImage: the size must be positive"), false;
  tabs_->setCurrentIndex(index);
  inspector_->view()->expandAll();
  // Batch mode: the tabs are in no window; a widget is laid out only once shown.
  const bool wasShown = tabs_->isVisible();
  if (!tabs_->window() || tabs_->window() == tabs_) {
    // Never below the tab's minimum: a layout squeezed past it draws its rows over each other (a
    // window would scroll instead). The picture is then taller or wider than asked, and says so.
    const QSize asked(width, height), size = asked.expandedTo(tabs_->minimumSizeHint());
    if (size != asked)
      emit log(LOGWARN, QString("saveTabImage: %1 x %2 is below the tab's minimum; the picture is %3 x %4")
                            .arg(width).arg(height).arg(size.width()).arg(size.height()));
    tabs_->resize(size);
    if (!wasShown) tabs_->show();
  }
  QCoreApplication::processEvents();
  const QImage image = tabs_->grab().toImage();
  if (!wasShown && tabs_->window() == tabs_) tabs_->hide();
  if (image.isNull() || !image.save(path)) return fail("saveTabImage: cannot write " + path), false;
  return true;
}

int RationalizePlugin::rewindTo(int k) {
  Run* r = run(debugModel_);
  if (!r) return fail("rewind: no traced growth in the debugger"), -1;
  if (k < 0) return fail(QString("rewind: fill %1 is out of range").arg(k)), -1;
  if (live_) return fail("rewind: a growth is running (pause does not do: cancel it first)"), -1;
  const bool wasTracing = trace_;
  trace_ = true;  // the replay feeds the debugger too
  // The debugged growth's own session and options (a faces correction's growth has a session of its own).
  const int model = addRun(startRun(r->surfaceId, r->session, r->options));
  trace_ = wasTracing;
  if (model < 0) return -1;
  // Step until fill k's record is closed (the next step has begun, or the growth has ended).
  Run* replay = run(model);
  while (replay->traces[0]->fillCount() <= k + 1 && !replay->growth->finished())
    if (step(model, 1) < 0) return -1;
  if (replay->traces[0]->fillCount() <= k)
    return fail(QString("rewind: the growth ended before fill %1").arg(k)), model;
  emit scriptInfo(QString("zomerationalize.rewindTo(%1)").arg(k));
  return model;
}
