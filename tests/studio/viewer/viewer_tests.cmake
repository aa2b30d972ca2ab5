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
find_program(ZOME_XVFB_RUN xvfb-run)
if(ZOME_XVFB_RUN)
  add_test(NAME studio_viewer COMMAND "${ZOME_XVFB_RUN}" -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:test_studio_viewer>)
else()
  add_test(NAME studio_viewer COMMAND test_studio_viewer)
endif()
set_tests_properties(studio_viewer PROPERTIES LABELS studio TIMEOUT 300)
