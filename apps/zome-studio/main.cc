// zome-studio [options] [files...]: the Zome Studio host. Files are opened in order; .ofs scripts
// among them run after the other files are loaded. -b runs without a window (a script is then
// required) and exits non-zero after a script error or a logged error.
#include <cstdio>
#include <memory>

#include <QApplication>
#include <QMouseEvent>
#include <QWheelEvent>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QMouseEvent>
#include <QWheelEvent>
#include <QSurfaceFormat>
#include <QTimer>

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

namespace {

bool wantsBatch(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const QString a = QString::fromLocal8Bit(argv[i]);
    if (a == "-b" || a == "--batch") return true;
  }
  return false;
}

bool isScript(const QString& path) { return path.toLower().endsWith(QLatin1String(".ofs")); }

}  // namespace

int main(int argc, char** argv) {
  const bool batch = wantsBatch(argc, argv);
  // Batch mode without a display still runs every command that does not draw.
  if (batch && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY") &&
      qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
#ifdef ZOME_STUDIO_HAVE_VIEWER
  QSurfaceFormat::setDefaultFormat(studio::viewerSurfaceFormat());
#endif
  QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("libzome"));
  QApplication::setApplicationName(QStringLiteral("Zome Studio"));
  QApplication::setApplicationVersion(QStringLiteral("0.1.0"));

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "Zome Studio: turn a freeform surface into a buildable Zometool model.\n"
      "Files (.obj .off .ply .stl surfaces, .zome.json models) are opened in order; .ofs scripts run after them."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addOption({{"b", "batch"}, "Batch mode: no window, run the scripts and exit (needs a .ofs script)."});
  parser.addOption({{"c", "console"}, "Log every message to the console as well."});
  parser.addOption({{"f", "fullscreen"}, "Start in full screen."});
  parser.addOption({{"t", "hide-toolbox"}, "Start with the toolbox dock hidden."});
  parser.addOption({"no-splash", "Accepted for compatibility (there is no splash screen)."});
  parser.addPositionalArgument("files", "Surfaces, models and .ofs scripts.", "[files...]");
  parser.process(app);

  studio::Logger& logger = studio::Logger::instance();
  logger.setBatch(batch);
  logger.setConsole(parser.isSet("console"));

  QStringList files, scripts;
  for (const QString& a : parser.positionalArguments()) (isScript(a) ? scripts : files) << a;
  if (batch && scripts.isEmpty()) {
    std::fprintf(stderr, "zome-studio: error: batch mode (-b) needs a .ofs script among the files\n");
    return 2;
  }

  studio::ObjectStore store;
  PluginFunctions::setObjectStore(&store);
  studio::PluginManager plugins(store, batch);
  studio::Core core(store, plugins);
  plugins.loadHandler = [&core](const QString& path) { return core.loadObject(path); };
  plugins.saveHandler = [&core](int id, const QString& path) { return core.saveObject(id, path); };
  QObject::connect(&store, &studio::ObjectStore::objectChanged, &plugins, &studio::PluginManager::notifyObjectUpdated);
  QObject::connect(&store, &studio::ObjectStore::objectRemoved, &plugins, &studio::PluginManager::notifyObjectDeleted);
  QObject::connect(&store, &studio::ObjectStore::allCleared, &plugins, &studio::PluginManager::notifyAllCleared);

  // The viewer: the window's central widget, or in batch mode a hidden one made on first use
  // (snapshots render offscreen; commands that do not draw never create it).
  std::unique_ptr<QWidget> hiddenViewer;
  QWidget* viewerWidget = nullptr;
#ifdef ZOME_STUDIO_HAVE_VIEWER
  studio::ViewerProxy* viewer = nullptr;
  auto makeViewer = [&store, &plugins](QWidget* parent) {
    auto* v = new studio::GLViewer(parent);
    v->setObjectStore(&store);
    QObject::connect(v, &studio::GLViewer::mouseEvent, &plugins, &studio::PluginManager::sendMouseEvent);
    QObject::connect(v, &studio::GLViewer::mouseWheelEvent, &plugins,
                     [&plugins, v](QWheelEvent* e) { plugins.sendWheelEvent(e, v->pickMode()); });
    QObject::connect(&plugins, &studio::PluginManager::viewUpdateRequested, v, &studio::GLViewer::updateView);
    // Every change of the pick mode (menu or PluginFunctions::setPickMode) reaches every plugin.
    QObject::connect(v, &studio::GLViewer::pickModeChanged, &plugins, &studio::PluginManager::notifyPickModeChanged);
    return v;
  };
  if (!batch) {
    auto* v = makeViewer(nullptr);
    viewerWidget = v;
    viewer = v;
  }
  core.setViewerFactory([&]() -> studio::ViewerProxy* {
    if (!viewer) {
      auto* v = makeViewer(nullptr);
      hiddenViewer.reset(v);
      viewer = v;
      v->resize(800, 600);
      PluginFunctions::setViewerProxy(viewer);
    }
    return viewer;
  });
  PluginFunctions::setViewerProxy(viewer);
#else
  core.setViewerFactory([]() -> studio::ViewerProxy* { return nullptr; });
#endif
  studio::ViewControl viewControl([&core] { return core.viewer(); });

  plugins.loadAll();
  studio::ScriptRunner scripts_(core, viewControl, plugins);

  std::unique_ptr<studio::MainWindow> window;
  if (!batch) {
    window = std::make_unique<studio::MainWindow>(core, store, plugins, viewerWidget);
    if (parser.isSet("hide-toolbox")) window->findChild<QWidget*>("ToolboxDock")->hide();
    if (parser.isSet("fullscreen")) window->showFullScreen();
    else window->show();
    for (const QString& f : files) window->openFile(f);
  } else {
    for (const QString& f : files) core.loadObject(f);
  }

  if (batch) {
    for (const QString& s : scripts) {
      if (!scripts_.runFile(s)) return 1;
      if (core.exitRequested()) break;
    }
    return logger.errorCount() > 0 ? 1 : 0;
  }
  QObject::connect(&core, &studio::Core::exitRequestedSignal, &app, &QApplication::quit, Qt::QueuedConnection);
  QTimer::singleShot(0, [&] {
    for (const QString& s : scripts) {
      scripts_.runFile(s);
      if (core.exitRequested()) break;
    }
  });
  const int rc = app.exec();
  PluginFunctions::setViewerProxy(nullptr);
  return rc;
}
