# test_studio_gui: the real host window (studio::Host, the plugins loaded from <build>/plugins)
# driven with QTest: a click in pick mode "seed" at a pixel computed from the camera, the seed
# marker in the frame, Grow/Pause/Step/Resume by their keyboard shortcuts, the model in the pixels,
# the window's model equal to the CLI's. Needs an X display: CTest runs it under `xvfb-run -a`
# (Mesa llvmpipe); without one it skips.
find_package(Qt5 COMPONENTS Widgets Test REQUIRED)
add_executable(test_studio_gui gui_test.cpp gui_test_main.cpp)
target_link_libraries(test_studio_gui PRIVATE zome_studio_host GTest::gtest Qt5::Test)
target_include_directories(test_studio_gui PRIVATE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(test_studio_gui PRIVATE
  ZOME_MESHES="${ZOME_MESHES}"
  ZOME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ZOME_CLI="$<TARGET_FILE:zome>"
  ZOME_STUDIO_PLUGINS="${ZOME_STUDIO_PLUGIN_DIR}")
add_dependencies(test_studio_gui zome Plugin-ZomeExport Plugin-ZomeRationalize Plugin-ZomeSymmetry)
zome_display_test(studio_gui test_studio_gui 1600x1200)
