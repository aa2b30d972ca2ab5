# Zome Studio tests (label `studio`): the common library (objects, jobs, engine bridge), the
# plugin machinery and the host in batch mode (zome-studio -b, .ofs scripts), headless
# (QT_QPA_PLATFORM=offscreen). The snapshot test runs under xvfb-run when the viewer is built.
find_package(Qt5 COMPONENTS Widgets Qml Test REQUIRED)
file(GLOB _src CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
add_executable(test_studio ${_src} studio_test_main.cpp studio_fixtures.hpp)
set_target_properties(test_studio PROPERTIES AUTOMOC ON)
target_link_libraries(test_studio PRIVATE studio_common GTest::gtest Qt5::Widgets Qt5::Test)
target_include_directories(test_studio PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/tests")
target_compile_definitions(test_studio PRIVATE
  ZOME_MESHES="${ZOME_MESHES}"
  ZOME_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
  ZOME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ZOME_CLI="$<TARGET_FILE:zome>"
  ZOME_STUDIO="$<TARGET_FILE:zome-studio>"
  ZOME_STUDIO_PLUGINS="${ZOME_STUDIO_PLUGIN_DIR}"
  ZOME_STUDIO_SCRIPTS="${CMAKE_CURRENT_SOURCE_DIR}/scripts"
  $<$<TARGET_EXISTS:studio_viewer>:ZOME_STUDIO_HAVE_VIEWER=1>)
add_dependencies(test_studio zome zome-studio Plugin-ZomeExport Plugin-ZomeRationalize)
set(_env "QT_QPA_PLATFORM=offscreen")
if(ZOME_SANITIZE)
  # Qt, fontconfig and Mesa keep allocations until exit; the suppressions name those libraries only.
  list(APPEND _env "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
endif()
gtest_discover_tests(test_studio DISCOVERY_TIMEOUT 60 PROPERTIES LABELS studio ENVIRONMENT "${_env}")

# The real window driven with QTest (under xvfb-run): tests/studio/gui.
if(TARGET zome_studio_host AND TARGET studio_viewer AND TARGET Plugin-ZomeRationalize)
  add_subdirectory(gui)
endif()
