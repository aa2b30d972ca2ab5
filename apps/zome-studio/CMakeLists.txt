# zome-studio: the Zome Studio host (main window, plugin loader, scripting, batch mode).
# No geometry here: objects come from libzome's readers, drawing from studio_viewer.
find_package(Qt5 COMPONENTS Widgets Qml REQUIRED)
add_executable(zome-studio
  main.cc
  Logger.cc Logger.hh
  Core.cc Core.hh
  PluginManager.cc PluginManager.hh
  ScriptRunner.cc ScriptRunner.hh
  ViewControl.cc ViewControl.hh
  MainWindow.cc MainWindow.hh)
set_target_properties(zome-studio PROPERTIES AUTOMOC ON)
target_link_libraries(zome-studio PRIVATE studio_common studio_baseplugin Qt5::Widgets Qt5::Qml)
if(TARGET studio_viewer)
  target_link_libraries(zome-studio PRIVATE studio_viewer)
  target_compile_definitions(zome-studio PRIVATE ZOME_STUDIO_HAVE_VIEWER=1)
endif()
# The plugins folder is found next to the executable's build folder: <build>/plugins.
target_compile_definitions(zome-studio PRIVATE ZOME_STUDIO_PLUGIN_DIR="${ZOME_STUDIO_PLUGIN_DIR}")
set_target_properties(zome-studio PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
