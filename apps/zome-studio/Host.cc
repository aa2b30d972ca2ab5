#include "Host.hh"

#include <QApplication>
#include <QMouseEvent>
#include <QTimer>
#include <QWheelEvent>

#include "Core.hh"
#include "Logger.hh"
#include "MainWindow.hh"
#include "PluginManager.hh"
#include "ScriptRunner.hh"
#include "ViewControl.hh"
#include "studio/common/ObjectStore.hh"
#include "studio/common/PluginFunctions.hh"
#ifdef ZOME_STUDIO_HAVE_VIEWER
#include "studio/viewer/GLViewer.hh"
#endif

namespace studio {

Host::Host(bool batch) : batch_(batch) {
  store_ = std::make_unique<ObjectStore>();
  PluginFunctions::setObjectStore(store_.get());
  plugins_ = std::make_unique<PluginManager>(*store_, batch);
  core_ = std::make_unique<Core>(*store_, *plugins_);
  plugins_->loadHandler = [this](const QString& path) { return core_->loadObject(path); };
  plugins_->saveHandler = [this](int id, const QString& path) { return core_->saveObject(id, path); };
  QObject::connect(store_.get(), &ObjectStore::objectChanged, plugins_.get(), &PluginManager::notifyObjectUpdated);
  QObject::connect(store_.get(), &ObjectStore::objectRemoved, plugins_.get(), &PluginManager::notifyObjectDeleted);
  QObject::connect(store_.get(), &ObjectStore::allCleared, plugins_.get(), &PluginManager::notifyAllCleared);

  // The viewer: the window's central widget, or in batch mode a hidden one made on first use
  // (snapshots render offscreen; commands that do not draw never create it).
  if (!batch_) viewerWidget_ = makeViewer();
  core_->setViewerFactory([this]() -> ViewerProxy* {
    if (!viewer_ && batch_) {
      hiddenViewer_.reset(makeViewer());
      if (hiddenViewer_) hiddenViewer_->resize(800, 600);
      viewerWidget_ = hiddenViewer_.get();
      PluginFunctions::setViewerProxy(viewer_);
    }
    return viewer_;
  });
  PluginFunctions::setViewerProxy(viewer_);
  viewControl_ = std::make_unique<ViewControl>([this] { return core_->viewer(); }, store_.get());

  plugins_->loadAll();
  scripts_ = std::make_unique<ScriptRunner>(*core_, *viewControl_, *plugins_);
  if (!batch_) {
    window_ = std::make_unique<MainWindow>(*core_, *store_, *plugins_, viewerWidget_);
    QObject::connect(core_.get(), &Core::exitRequestedSignal, qApp, &QApplication::quit, Qt::QueuedConnection);
  }
}

Host::~Host() {
  PluginFunctions::setViewerProxy(nullptr);
  window_.reset();  // and the window's viewer and the plugins' toolboxes with it
  scripts_.reset();
  viewControl_.reset();
  hiddenViewer_.reset();
  core_.reset();
  plugins_.reset();
  PluginFunctions::setObjectStore(nullptr);
  store_.reset();
}

QWidget* Host::makeViewer() {
#ifdef ZOME_STUDIO_HAVE_VIEWER
  auto* v = new GLViewer(nullptr);
  v->setObjectStore(store_.get());
  PluginManager* plugins = plugins_.get();
  QObject::connect(v, &GLViewer::mouseEvent, plugins, &PluginManager::sendMouseEvent);
  QObject::connect(v, &GLViewer::mouseWheelEvent, plugins,
                   [plugins, v](QWheelEvent* e) { plugins->sendWheelEvent(e, v->pickMode()); });
  QObject::connect(plugins, &PluginManager::viewUpdateRequested, v, &GLViewer::updateView);
  // Every change of the pick mode (menu or PluginFunctions::setPickMode) reaches every plugin.
  QObject::connect(v, &GLViewer::pickModeChanged, plugins, &PluginManager::notifyPickModeChanged);
  // ... and so does a change of the action mode (Picking > Move), which ends any pick mode's clicks.
  QObject::connect(v, &GLViewer::actionModeChanged, plugins, [plugins, v] { plugins->notifyPickModeChanged(v->pickMode()); });
  viewer_ = v;
  return v;
#else
  return nullptr;
#endif
}

void Host::openFiles(const QStringList& files) {
  for (const QString& f : files) {
    if (window_) window_->openFile(f);
    else core_->loadObject(f);
  }
}

int Host::runBatch(const QStringList& scriptFiles) {
  for (const QString& s : scriptFiles) {
    if (!scripts_->runFile(s)) return 1;
    if (core_->exitRequested()) break;
  }
  return Logger::instance().errorCount() > 0 ? 1 : 0;
}

int Host::exec(const QStringList& scriptFiles) {
  QTimer::singleShot(0, [this, scriptFiles] {
    for (const QString& s : scriptFiles) {
      scripts_->runFile(s);
      if (core_->exitRequested()) break;
    }
  });
  return QApplication::exec();
}

}  // namespace studio
