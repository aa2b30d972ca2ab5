# zome-studio: the Zome Studio host (main window, plugin loader, scripting, batch mode).
# No geometry here: objects come from libzome's readers, drawing from studio_viewer.
# zome_studio_host is everything but main.cc, so the GUI tests (tests/studio/gui) build the same
# host in-process (studio::Host) and click on its window.
find_package(Qt5 COMPONENTS Widgets Qml REQUIRED)
add_library(zome_studio_host STATIC
  Host.cc Host.hh
  Logger.cc Logger.hh
  Core.cc Core.hh
  PluginManager.cc PluginManager.hh
  ScriptRunner.cc ScriptRunner.hh
  ViewControl.cc ViewControl.hh
  MainWindow.cc MainWindow.hh)
set_target_properties(zome_studio_host PROPERTIES AUTOMOC ON)
target_include_directories(zome_studio_host PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(zome_studio_host PUBLIC studio_common studio_baseplugin Qt5::Widgets Qt5::Qml)
if(TARGET studio_viewer)
  target_link_libraries(zome_studio_host PUBLIC studio_viewer)
  target_compile_definitions(zome_studio_host PUBLIC ZOME_STUDIO_HAVE_VIEWER=1)
endif()
# The plugins folder is found next to the executable's build folder: <build>/plugins.
target_compile_definitions(zome_studio_host PRIVATE ZOME_STUDIO_PLUGIN_DIR="${ZOME_STUDIO_PLUGIN_DIR}")

add_executable(zome-studio main.cc)
target_link_libraries(zome-studio PRIVATE zome_studio_host)
set_target_properties(zome-studio PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
