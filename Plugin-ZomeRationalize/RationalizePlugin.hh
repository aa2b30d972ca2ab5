#pragma once
/// @file RationalizePlugin.hh
/// Plugin-ZomeRationalize: pick a seed on a surface, grow a Zome model live, step through fills.
/// Everything geometric is libzome's (zome::Session / zome::Growth); this plugin turns widgets and
/// script calls into zome::RationalizeOptions, drives the growth on a studio::Job and shows the
/// growth's snapshots and events. Buttons call the script slots (one code path).
#include <atomic>
#include <map>
#include <memory>
#include <string>

#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

#include "studio/BasePlugin/BaseInterface.hh"
#include "studio/BasePlugin/LoadSaveInterface.hh"
#include "studio/BasePlugin/LoggingInterface.hh"
#include "studio/BasePlugin/MouseInterface.hh"
#include "studio/BasePlugin/PickingInterface.hh"
#include "studio/BasePlugin/ProcessInterface.hh"
#include "studio/BasePlugin/ScriptInterface.hh"
#include "studio/BasePlugin/StatusbarInterface.hh"
#include "studio/BasePlugin/ToolboxInterface.hh"
#include "zome/events.hpp"
#include "zome/rationalize.hpp"

namespace zome {
class Session;
class Growth;
}  // namespace zome
namespace studio {
class EngineBridge;
class Job;
struct Overlay;
}  // namespace studio
class QTabWidget;
class RationalizeToolbox;
class DebuggerWidget;
class InspectorWidget;

class RationalizePlugin : public QObject,
                          BaseInterface,
                          ToolboxInterface,
                          LoggingInterface,
                          PickingInterface,
                          MouseInterface,
                          ProcessInterface,
                          ScriptInterface,
                          StatusbarInterface,
                          LoadSaveInterface {
  Q_OBJECT
  Q_INTERFACES(BaseInterface ToolboxInterface LoggingInterface PickingInterface MouseInterface ProcessInterface
                   ScriptInterface StatusbarInterface LoadSaveInterface)
  Q_PLUGIN_METADATA(IID "org.libzome.studio.Plugin-ZomeRationalize")

public:
  RationalizePlugin();
  ~RationalizePlugin() override;
  QString name() override { return QStringLiteral("ZomeRationalize"); }
  QString description() override { return QStringLiteral("Grow a Zome model over a surface: seed, live growth, steps"); }

signals:
  void updateView() override;
  void updatedObject(int objectId) override;
  void setSlotDescription(QString slotName, QString slotDescription, QStringList parameters,
                          QStringList descriptions) override;
  void addToolbox(QString name, QWidget* widget) override;
  void log(Logtype type, QString message) override;
  void log(QString message) override;
  void addPickMode(const std::string& mode) override;
  void startJob(QString jobId, QString description, int min, int max, bool blocking) override;
  void setJobState(QString jobId, int value) override;
  void finishJob(QString jobId) override;
  void scriptInfo(QString functionName) override;
  void showStatusMessage(QString message, int timeout) override;
  void save(int id, QString filename) override;

private slots:
  void initializePlugin() override;
  void pluginsInitialized() override;
  void slotMouseEvent(QMouseEvent* event) override;
  void slotPickModeChanged(const std::string& mode) override;
  void canceledJob(QString jobId) override;
  void objectDeleted(int id) override;
  void slotAllCleared() override;

public slots:
  void noguiSupported() {}
  QString version() override { return QStringLiteral("1.0"); }

  // ---- parameters (names of zome::parameters())
  bool setParameter(QString name, double value);
  double parameter(QString name);
  bool setFaces(int faces);
  bool setScale(double b0);
  bool setHeight(double metres);
  bool setWidth(double metres);

  // ---- seed
  bool setSeedVertex(int surfaceId, int vertex);
  /// The chosen seed vertex of the surface, -1 for the harmonic centre (the default).
  int seedVertex(int surfaceId);
  int harmonicCentreVertex(int surfaceId);
  bool setSeedCentre(int surfaceId);
  /// What a click in pick mode "seed" does, at a viewer pixel: the ORIGINAL vertex picked there
  /// becomes the seed of its surface. Returns it, or -1 when no surface is under the pixel.
  int pickSeedAt(int x, int y);
  /// Colour map of G of the current seed on the surface.
  bool showField(int surfaceId);

  // ---- growth
  int grow(int surfaceId);
  int start(int surfaceId);
  int step(int modelId, int n);
  bool finish(int modelId);
  bool pause();
  bool resume();
  bool cancel();
  bool reset();

  // ---- the search trace (opt-in: recording every candidate slows growth down)
  /// Record the search trace of the next growths (as `zome rationalize --trace`). Default off.
  bool setTrace(bool on);
  /// The trace record of fill k of the model (the JSON line `--trace` writes), "" if none.
  QString fillTrace(int modelId, int k);
  /// The model the Debugger and Inspector tabs show (-1 before a traced growth).
  int debugModel() { return debugModel_; }
  /// What "Rewind to here" does: a new growth of the debugged model's surface, replayed to the end
  /// of fill k (start + step until fill k is recorded: the growth is deterministic). Returns the new model id.
  int rewindTo(int k);

  /// Rows of an Inspector group ("repairs", "refused" or "holes") for the debugged model; -1 for another name.
  int inspectorCount(QString group);
  /// What selecting row k of the Inspector's repairs does (the removed panels ghosted, the place
  /// marked on the model); returns that repair's trace record (JSON text), "" if there is no row k.
  QString inspectRepair(int k);
  /// What clicking fill k in the Debugger's history and then candidate `id` in its search tree
  /// does (the fill's panels highlighted, the candidate ghosted with what it collided with);
  /// returns the candidate's trace record (JSON text), "" if there is no such fill or candidate.
  QString inspectCandidate(int k, int id);
  /// A picture of one tab of the Rationalize toolbox ("Grow", "Debugger", "Inspector"), width × height
  /// pixels, the Inspector's groups expanded, as PNG (docs screenshots from batch scripts).
  bool saveTabImage(QString tab, QString path, int width, int height);

  // ---- results
  QString report(int modelId);
  QString modelJson(int modelId);
  int chosenTry(int modelId);
  bool showDistance(int modelId);
  bool exportModel(int modelId, QString path);
  /// The surface files (.obj .off .ply .stl) of a folder, sorted (scripts have no directory listing).
  QStringList listSurfaces(QString folder);

protected:
  /// The tabs moved into a window: the toolbox's shortcuts go with them (RationalizeToolbox::attachShortcuts).
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  struct SurfaceState;
  struct Run;
  SurfaceState* surfaceState(int surfaceId);
  /// The surface's session at the current scale with its seed applied (prepared on a Job).
  std::shared_ptr<zome::Session> prepare(int surfaceId);
  Run* run(int modelId);
  // A growth of `session` with options `o`, observed by the bridge (and traced when tracing is on).
  std::unique_ptr<Run> startRun(int surfaceId, std::shared_ptr<zome::Session> session, zome::RationalizeOptions o);
  // Grows model `modelId`'s run to its end while the view follows it; false if it did not finish.
  bool growLive(int modelId);
  // Shows a started run as a new model object of its surface; returns the object's id (-1 for none).
  int addRun(std::unique_ptr<Run> r);
  bool runJob(const QString& description, const std::function<void(studio::Job&)>& work);
  void finishUnfinished(const zome::Session* session);
  void refreshLive();
  void showSnapshot(Run& r);
  void showResult(int modelId);
  void showSeedMarkers(int surfaceId);
  void updateToolbox();
  void fail(const QString& message);
  // The Debugger and Inspector tabs: fed from the trace of the model shown, on the GUI thread (after each step).
  void feedDebugger(int modelId);
  void showCandidate(const QString& candidateJson);
  void showFillPanels(long k);
  void showInspected(const QString& entryJson);
  void setDebugOverlay(const QString& name, const studio::Overlay& overlay);
  int currentSurface();
  int latestModel();

  zome::RationalizeOptions options_;
  std::map<int, std::unique_ptr<SurfaceState>> surfaces_;
  std::map<int, std::unique_ptr<Run>> runs_;
  RationalizeToolbox* toolbox_ = nullptr;
  DebuggerWidget* debugger_ = nullptr;
  InspectorWidget* inspector_ = nullptr;
  int debugModel_ = -1;
  studio::EngineBridge* bridge_ = nullptr;
  zome::Growth* live_ = nullptr;  // the growth a job is driving now (GUI thread reads)
  int liveModel_ = -1;
  studio::Job* job_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QTimer refresh_;
  int jobCounter_ = 0;
  QString lastJobError_;  // the last job's error text (empty: it ended well or was cancelled)
  int currentSurface_ = -1;
  bool trace_ = false;
  zome::SegmentEvent lastSegment_;
  bool haveSegment_ = false;
};
