// The viewer tests need a QApplication with a display (xvfb-run -a in CTest). Without one, the
// GL tests skip (ViewerEnv::haveDisplay) and the pure camera tests still run.
#include <cstdlib>

#include <QApplication>
#include <gtest/gtest.h>

#include "viewer_env.hh"

namespace viewer_env {
bool haveDisplay = false;
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const char* platform = std::getenv("QT_QPA_PLATFORM");
  const char* display = std::getenv("DISPLAY");
  viewer_env::haveDisplay = (display && *display) && !(platform && std::string(platform) == "offscreen");
  if (!viewer_env::haveDisplay) qputenv("QT_QPA_PLATFORM", "offscreen");  // QApplication would abort on xcb
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
