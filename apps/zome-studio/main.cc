// zome-studio [options] [files...]: the Zome Studio host. Files are opened in order; .ofs scripts
// among them run after the other files are loaded. -b runs without a window (a script is then
// required) and exits non-zero after a script error or a logged error.
#include <cstdio>
#include <memory>

#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>

#include "Host.hh"
#include "Logger.hh"
#include "MainWindow.hh"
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

  studio::Host host(batch);
  if (batch) {
    host.openFiles(files);
    return host.runBatch(scripts);
  }
  studio::MainWindow& window = *host.window();
  if (parser.isSet("hide-toolbox")) window.findChild<QWidget*>("ToolboxDock")->hide();
  if (parser.isSet("fullscreen")) window.showFullScreen();
  else window.show();
  host.openFiles(files);
  return host.exec(scripts);
}
