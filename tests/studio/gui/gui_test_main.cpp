// The GUI tests need a QApplication on a real display (xvfb-run -a in CTest), set up as
// zome-studio's main() does (the viewer's GL 3.3 core format, shared contexts); without a display
// they skip.
#include <cstdlib>
#include <string>

#include <QApplication>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "studio/viewer/GLViewer.hh"

bool guiHaveDisplay = false;

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const char* platform = std::getenv("QT_QPA_PLATFORM");
  const char* display = std::getenv("DISPLAY");
  guiHaveDisplay = (display && *display) && !(platform && std::string(platform) == "offscreen");
  if (!guiHaveDisplay) qputenv("QT_QPA_PLATFORM", "offscreen");
  // Window settings and recent files go to a scratch folder, never the user's.
  QTemporaryDir config;
  qputenv("XDG_CONFIG_HOME", config.path().toUtf8());
  qputenv("ZOME_STUDIO_PLUGIN_PATH", ZOME_STUDIO_PLUGINS);
  QSurfaceFormat::setDefaultFormat(studio::viewerSurfaceFormat());
  QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("libzome"));
  QApplication::setApplicationName(QStringLiteral("Zome Studio test"));
  return RUN_ALL_TESTS();
}
