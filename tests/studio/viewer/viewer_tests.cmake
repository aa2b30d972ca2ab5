# test_studio_viewer: GLViewer snapshots, picking, overlays, instancing (viewer_render_test.cpp) and
# the camera math (camera_test.cpp). The GL tests need a display: CTest runs the binary under
# `xvfb-run -a` (Mesa llvmpipe); run by hand without a display, they skip.
# Included from studio/viewer/CMakeLists.txt at the end of the top-level CMakeLists (after
# enable_testing), so paths are spelled from this file's folder.
set(_dir "${CMAKE_CURRENT_LIST_DIR}")
find_package(GTest REQUIRED)
find_package(Qt5 COMPONENTS Test REQUIRED)
add_executable(test_studio_viewer "${_dir}/viewer_test_main.cpp" "${_dir}/viewer_render_test.cpp"
  "${_dir}/camera_test.cpp" "${_dir}/viewer_env.hh")
target_link_libraries(test_studio_viewer PRIVATE studio_viewer libzome GTest::gtest Qt5::Test)
target_compile_definitions(test_studio_viewer PRIVATE
  ZOME_MESHES="${ZOME_MESHES}"
  ZOME_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
  ZOME_VIEWER_TEST_DATA="${_dir}/data")
target_include_directories(test_studio_viewer PRIVATE "${_dir}")
zome_display_test(studio_viewer test_studio_viewer 1280x1024)  # tests/CMakeLists.txt
if(ZOME_SANITIZE)
  # Qt, X and Mesa keep allocations until exit: the studio's suppressions (libraries only).
  set_tests_properties(studio_viewer PROPERTIES ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/studio/lsan.supp:print_suppressions=0")
endif()
