#include "MainWindow.hh"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTextEdit>
#include <QToolBox>

#include "Core.hh"
#include "Logger.hh"
#include "PluginManager.hh"
#include "ViewControl.hh"
#include "studio/common/ObjectStore.hh"
#include "studio/common/PluginFunctions.hh"
#include "studio/common/SurfaceObject.hh"
#include "studio/common/ViewerProxy.hh"

namespace studio {

MainWindow::MainWindow(Core& core, ObjectStore& store, PluginManager& plugins, QWidget* viewer)
    : core_(core), store_(store), plugins_(plugins), viewer_(viewer) {
  setWindowTitle(QStringLiteral("Zome Studio"));
  setObjectName(QStringLiteral("ZomeStudioMainWindow"));
  setAcceptDrops(true);
  if (!viewer_) {
    auto* label = new QLabel(QStringLiteral("Built without the OpenGL viewer (studio/viewer)."));
    label->setAlignment(Qt::AlignCenter);
    viewer_ = label;
  }
  setCentralWidget(viewer_);

  objectList_ = new QListWidget;
  auto* objectDock = new QDockWidget(QStringLiteral("Objects"), this);
  objectDock->setObjectName(QStringLiteral("ObjectDock"));
  objectDock->setWidget(objectList_);
  addDockWidget(Qt::LeftDockWidgetArea, objectDock);
  connect(objectList_, &QListWidget::itemChanged, this, &MainWindow::objectItemChanged);

  toolbox_ = new QToolBox;
  toolboxDock_ = new QDockWidget(QStringLiteral("Toolboxes"), this);
  toolboxDock_->setObjectName(QStringLiteral("ToolboxDock"));
  toolboxDock_->setWidget(toolbox_);
  addDockWidget(Qt::RightDockWidgetArea, toolboxDock_);

  log_ = new QTextEdit;
  log_->setReadOnly(true);
  logDock_ = new QDockWidget(QStringLiteral("Log"), this);
  logDock_->setObjectName(QStringLiteral("LogDock"));
  logDock_->setWidget(log_);
  addDockWidget(Qt::BottomDockWidgetArea, logDock_);

  statusBar()->showMessage(QStringLiteral("Ready"));
  buildMenus();

  connect(&Logger::instance(), &Logger::messageLogged, this, &MainWindow::appendLog);
  connect(&store_, &ObjectStore::objectAdded, this, &MainWindow::refreshObjects);
  connect(&store_, &ObjectStore::objectChanged, this, &MainWindow::refreshObjects);
  connect(&store_, &ObjectStore::allCleared, this, &MainWindow::refreshObjects);
  connect(&store_, &ObjectStore::objectRemoved, this, [this](int) { QMetaObject::invokeMethod(this, "refreshObjects", Qt::QueuedConnection); });
  connect(&plugins_, &PluginManager::toolboxAdded, this, &MainWindow::addToolbox);
  connect(&plugins_, &PluginManager::statusMessage, this, [this](QString m, int t) { statusBar()->showMessage(m, t); });
  connect(&plugins_, &PluginManager::jobStarted, this, &MainWindow::jobStarted);
  connect(&plugins_, &PluginManager::jobStateChanged, this, &MainWindow::jobState);
  connect(&plugins_, &PluginManager::jobFinished, this, &MainWindow::jobFinished);
  connect(&plugins_, &PluginManager::pickModeAdded, this, &MainWindow::addPickMode);
  // The plugins are loaded before the window exists (main.cc): take what they registered already.
  for (const PluginManager::Toolbox& t : plugins_.toolboxes()) addToolbox(t.pluginName, t.name, t.widget);
  for (const std::string& mode : plugins_.pickModes()) addPickMode(QString::fromStdString(mode));
  connect(&core_, &Core::viewerResizeRequested, this, [this](int w, int h) {
    // The window grows or shrinks by the difference, so the viewer gets exactly w × h.
    resize(size() + QSize(w, h) - viewer_->size());
  });

  QSettings settings;
  restoreGeometry(settings.value("MainWindow/geometry").toByteArray());
  restoreState(settings.value("MainWindow/state").toByteArray());
  if (!settings.contains("MainWindow/geometry")) resize(1280, 800);
}

MainWindow::~MainWindow() = default;

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(QStringLiteral("&File"));
  file->addAction(QStringLiteral("&Open..."), this, &MainWindow::open, QKeySequence(Qt::CTRL | Qt::Key_O));
  file->addAction(QStringLiteral("&Save..."), this, &MainWindow::save, QKeySequence(Qt::CTRL | Qt::Key_S));
  recentMenu_ = file->addMenu(QStringLiteral("Recent files"));
  rebuildRecentMenu();
  file->addAction(QStringLiteral("Snapshot"), this, &MainWindow::snapshot, QKeySequence(Qt::Key_Print));
  file->addSeparator();
  file->addAction(QStringLiteral("&Quit"), this, &QWidget::close, QKeySequence::Quit);

  QMenu* view = menuBar()->addMenu(QStringLiteral("&View"));
  view->addAction(QStringLiteral("View all"), this, [] { PluginFunctions::viewAll(); }, QKeySequence(Qt::Key_Space));
  view->addAction(QStringLiteral("View home"), this, [] {
    if (ViewerProxy* v = PluginFunctions::viewer()) v->viewHome();
  });
  // The standard views (viewcontrol.setViewPreset), Ctrl+1 .. Ctrl+6 in menu order.
  QMenu* presets = view->addMenu(QStringLiteral("Standard views"));
  const QStringList& names = ViewControl::viewPresetNames();
  for (int i = 0; i < names.size(); ++i) {
    const QString name = names[i];
    QAction* a = presets->addAction(name.left(1).toUpper() + name.mid(1), this,
                                    [name] { ViewControl::showViewPreset(PluginFunctions::viewer(), name); },
                                    QKeySequence(Qt::CTRL | (Qt::Key_1 + i)));
    a->setObjectName(QStringLiteral("view:") + name);
  }
  // Wireframe of every surface (viewcontrol.setDrawMode): the check mark shows whether all have it.
  QAction* wireframe = view->addAction(QStringLiteral("Wireframe"));
  wireframe->setObjectName(QStringLiteral("view:wireframe"));
  wireframe->setCheckable(true);
  wireframe->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_W));
  connect(wireframe, &QAction::triggered, this, [this](bool on) { ViewControl::setWireframe(store_, -1, on); });
  connect(view, &QMenu::aboutToShow, this, [this, wireframe] {
    bool all = false;
    for (int id : store_.ids())
      if (auto* s = store_.get<SurfaceObject>(id)) {
        all = s->wireframe;
        if (!all) break;
      }
    wireframe->setChecked(all);
  });
  view->addSeparator();
  QAction* toolbox = toolboxDock_->toggleViewAction();
  toolbox->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_T));
  view->addAction(toolbox);
  QAction* log = logDock_->toggleViewAction();
  log->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
  view->addAction(log);

  pickMenu_ = menuBar()->addMenu(QStringLiteral("&Picking"));
  pickMenu_->addAction(QStringLiteral("Move (camera)"), this, [] { PluginFunctions::setActionMode(ActionMode::Move); });
  pickMenu_->addSeparator();
}

int MainWindow::openFile(const QString& path) {
  const int id = core_.openFile(path, [this](const QString& error) {
    QMessageBox::warning(this, QStringLiteral("Zome Studio"), QStringLiteral("Cannot open the file:\n") + error);
  });
  if (id > 0) {
    rememberRecent(QFileInfo(path).absoluteFilePath());
    if (store_.size() == 1) PluginFunctions::viewAll();
  }
  return id;
}

void MainWindow::open() {
  QSettings settings;
  const QString dir = settings.value("Core/File/LastDirectory").toString();
  const QStringList files = QFileDialog::getOpenFileNames(this, QStringLiteral("Open"), dir, Core::loadFilters());
  for (const QString& f : files) {
    settings.setValue("Core/File/LastDirectory", QFileInfo(f).absolutePath());
    openFile(f);
  }
}

int MainWindow::selectedObject() const {
  QListWidgetItem* item = objectList_->currentItem();
  if (item) return item->data(Qt::UserRole).toInt();
  const std::vector<int> ids = store_.ids();
  return ids.empty() ? -1 : ids.back();
}

void MainWindow::save() {
  const int id = selectedObject();
  if (id < 0) {
    QMessageBox::information(this, QStringLiteral("Zome Studio"), QStringLiteral("There is no object to save."));
    return;
  }
  const QString filters = core_.saveFilters(id);
  if (filters.isEmpty()) {
    QMessageBox::information(this, QStringLiteral("Zome Studio"),
                             QStringLiteral("No file plugin saves this kind of object."));
    return;
  }
  QString chosenFilter;
  const QString path = QFileDialog::getSaveFileName(this, QStringLiteral("Save"), QString(), filters, &chosenFilter);
  if (path.isEmpty()) return;
  if (!core_.saveObject(id, path))
    QMessageBox::warning(this, QStringLiteral("Zome Studio"), QStringLiteral("Saving failed; see the log."));
}

void MainWindow::snapshot() { core_.snapshot(); }

void MainWindow::rememberRecent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value(kRecentFilesKey).toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecent) recent.removeLast();
  settings.setValue(kRecentFilesKey, recent);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = QSettings().value(kRecentFilesKey).toStringList();
  for (const QString& path : recent)
    recentMenu_->addAction(path, this, [this, path] { openFile(path); });
  recentMenu_->setEnabled(!recent.isEmpty());
}

void MainWindow::appendLog(Logtype type, QString source, QString message) {
  static const char* colours[] = {"#606060", "#000000", "#1a5fb4", "#b5835a", "#c01c28"};  // status out info warn err
  if (type == LOGSTATUS) statusBar()->showMessage(message, 5000);
  log_->append(QString("<span style=\"color:%1\">[%2] %3</span>")
                   .arg(colours[type], source.toHtmlEscaped(), message.toHtmlEscaped()));
}

void MainWindow::refreshObjects() {
  // Called on every change of every object (a live growth changes its model 15-20 times a second):
  // items are updated in place, and only what they show: a rebuilt list repaints at every change,
  // and each repaint takes CPU from the growth.
  refreshing_ = true;
  const std::vector<int> ids = store_.ids();
  if (objectList_->count() != int(ids.size())) {
    const int current = objectList_->currentItem() ? objectList_->currentItem()->data(Qt::UserRole).toInt() : -1;
    objectList_->clear();
    for (int id : ids) {
      auto* item = new QListWidgetItem;
      item->setData(Qt::UserRole, id);
      item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
      objectList_->addItem(item);
      if (id == current) objectList_->setCurrentItem(item);
    }
  }
  for (int row = 0; row < int(ids.size()); ++row) {
    QListWidgetItem* item = objectList_->item(row);
    const BaseObject* o = store_.get(ids[size_t(row)]);
    const QString text = QString("%1  %2 (%3)").arg(o->id()).arg(o->name, o->dataType(DATA_SURFACE) ? "surface" : "model");
    const Qt::CheckState check = o->visible ? Qt::Checked : Qt::Unchecked;
    if (item->data(Qt::UserRole).toInt() != o->id()) item->setData(Qt::UserRole, o->id());
    if (item->text() != text) item->setText(text);
    if (item->checkState() != check) item->setCheckState(check);
    if (item->toolTip() != o->fileName) item->setToolTip(o->fileName);
  }
  refreshing_ = false;
}

void MainWindow::objectItemChanged(QListWidgetItem* item) {
  if (refreshing_) return;
  BaseObject* o = store_.get(item->data(Qt::UserRole).toInt());
  if (!o) return;
  const bool visible = item->checkState() == Qt::Checked;
  if (o->visible == visible) return;
  o->visible = visible;
  store_.notifyChanged(o->id());
}

void MainWindow::addToolbox(QString pluginName, QString name, QWidget* widget) {
  if (!widget) return;
  toolbox_->addItem(widget, name.isEmpty() ? pluginName : name);
}

void MainWindow::addPickMode(QString mode) {
  QAction* a = pickMenu_->addAction(mode);
  a->setObjectName(QStringLiteral("pickMode:") + mode);
  connect(a, &QAction::triggered, this, [mode] {
    // Picking first: the plugins, told of the new pick mode (pickModeChanged), see the mode active.
    PluginFunctions::setActionMode(ActionMode::Picking);
    PluginFunctions::setPickMode(mode.toStdString());
  });
}

void MainWindow::jobStarted(QString jobId, QString description, int min, int max) {
  JobWidgets& job = jobs_[jobId];
  if (!job.box) {
    job.box = new QWidget;
    auto* layout = new QHBoxLayout(job.box);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(new QLabel(description));
    job.bar = new QProgressBar;
    job.bar->setMaximumWidth(200);
    layout->addWidget(job.bar);
    auto* cancel = new QPushButton(QStringLiteral("Cancel"));
    layout->addWidget(cancel);
    connect(cancel, &QPushButton::clicked, this, [this, jobId] { plugins_.notifyJobCanceled(jobId); });
    statusBar()->addPermanentWidget(job.box);
  }
  job.bar->setRange(min, max);
  // A job of unknown length shows a busy bar. (Its animation repaints only the bar: the GL view is
  // a native window of its own, so a widget's repaint does not recompose it; docs/studio.md.)
  job.bar->setVisible(true);
}

void MainWindow::jobState(QString jobId, int value) {
  auto it = jobs_.find(jobId);
  if (it != jobs_.end()) it->second.bar->setValue(value);
}

void MainWindow::jobFinished(QString jobId) {
  auto it = jobs_.find(jobId);
  if (it == jobs_.end()) return;
  statusBar()->removeWidget(it->second.box);
  it->second.box->deleteLater();
  jobs_.erase(it);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile()) openFile(url.toLocalFile());
  event->acceptProposedAction();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  QSettings settings;
  settings.setValue("MainWindow/geometry", saveGeometry());
  settings.setValue("MainWindow/state", saveState());
  QMainWindow::closeEvent(event);
}

}  // namespace studio
