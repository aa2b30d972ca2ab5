# studio_viewer: the OpenGL viewer widget (docs/studio.md, "The viewer"). OpenGL 3.3 core through
# GLEW, a QOpenGLWindow (in a window container) for the view and QOpenGLContext/QOffscreenSurface for snapshots
# and picks while hidden.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED)
find_package(GLEW REQUIRED)

add_library(studio_viewer STATIC
  Camera.cc Camera.hh
  DrawData.cc DrawData.hh
  Shaders.cc Shaders.hh
  Renderer.cc Renderer.hh
  GLViewer.cc GLViewer.hh)
target_include_directories(studio_viewer PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(studio_viewer PUBLIC studio_common Qt5::Widgets Qt5::OpenGL Qt5::Gui
  PRIVATE GLEW::GLEW OpenGL::GL)
set_target_properties(studio_viewer PROPERTIES AUTOMOC ON)

# The viewer's tests (tests/studio/viewer) are defined at the end of the top-level CMakeLists,
# after enable_testing() there (a deferred call may include a file, not add a subdirectory).
if(ZOME_BUILD_TESTS)
  cmake_language(DEFER DIRECTORY "${PROJECT_SOURCE_DIR}" CALL include
                 "${PROJECT_SOURCE_DIR}/tests/studio/viewer/viewer_tests.cmake")
endif()
