# Zome Studio's shared parts (see docs/studio.md):
#   studio_baseplugin  the plugin interfaces (header-only, OpenFlipper's names)
#   studio_common      (shared library) object types, object store, PluginFunctions, engine bridge, jobs
#   studio_viewer      the OpenGL viewer widget (studio/viewer, when present)
# and zome_studio_plugin(NAME SOURCES...), which a Plugin-* folder calls (like OpenFlipper's
# two-line plugin CMakeLists) to build a Qt plugin MODULE into <build>/plugins.
set(CMAKE_AUTOMOC ON)
set(ZOME_STUDIO_PLUGIN_DIR "${CMAKE_BINARY_DIR}/plugins" CACHE INTERNAL "Where Zome Studio plugins are built")

add_library(studio_baseplugin INTERFACE)
target_include_directories(studio_baseplugin INTERFACE "${PROJECT_SOURCE_DIR}")
target_link_libraries(studio_baseplugin INTERFACE Qt5::Core Qt5::Widgets)

file(GLOB _common_src CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/common/*.cc")
file(GLOB _common_hdr CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/common/*.hh")
# SHARED, as OpenFlipper's PluginLib: the host and every plugin module must see ONE object store,
# one viewer proxy and one set of meta-objects (a static copy per plugin would each have their own).
add_library(studio_common SHARED ${_common_src} ${_common_hdr})
target_include_directories(studio_common PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(studio_common PUBLIC studio_baseplugin libzome Qt5::Core Qt5::Gui Qt5::Widgets)
set_target_properties(studio_common PROPERTIES AUTOMOC ON)
# A missing moc output or libzome symbol must fail here, not when the host loads a plugin.
target_link_options(studio_common PRIVATE "LINKER:--no-undefined")

option(ZOME_STUDIO_VIEWER "Build the OpenGL viewer (studio/viewer); OFF: the host runs without drawing" ON)
if(ZOME_STUDIO_VIEWER AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/viewer/CMakeLists.txt")
  add_subdirectory(viewer)
endif()

# zome_studio_plugin(NAME SOURCES...): a Qt plugin module <build>/plugins/lib<NAME>.so that links
# studio_common (and through it libzome). Usage in Plugin-X/CMakeLists.txt:
#   zome_studio_plugin(Plugin-X XPlugin.cc XPlugin.hh)
function(zome_studio_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE studio_common studio_baseplugin)
  set_target_properties(${name} PROPERTIES
    AUTOMOC ON
    LIBRARY_OUTPUT_DIRECTORY "${ZOME_STUDIO_PLUGIN_DIR}"
    PREFIX "lib")
endfunction()
