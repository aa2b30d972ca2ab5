#pragma once
#include <string>

namespace viewer_env {
/// True when an X display is there (the tests run under xvfb-run -a); GL tests skip otherwise.
extern bool haveDisplay;
}  // namespace viewer_env

#define REQUIRE_DISPLAY()                                                        \
  do {                                                                           \
    if (!viewer_env::haveDisplay) GTEST_SKIP() << "no X display (run under xvfb-run -a)"; \
  } while (0)
