# zome_rationalize_widgets: the step-through debugger and the deadlock inspector of
# Plugin-ZomeRationalize (Qt widgets fed the search trace's JSON records, zome/trace.hpp).
# A small static library so the plugin and the headless widget tests share it.
add_library(zome_rationalize_widgets STATIC
  ${CMAKE_CURRENT_LIST_DIR}/DebuggerWidget.cc ${CMAKE_CURRENT_LIST_DIR}/DebuggerWidget.hh
  ${CMAKE_CURRENT_LIST_DIR}/InspectorWidget.cc ${CMAKE_CURRENT_LIST_DIR}/InspectorWidget.hh)
set_target_properties(zome_rationalize_widgets PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)  # linked into the plugin module
target_include_directories(zome_rationalize_widgets PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(zome_rationalize_widgets PUBLIC Qt5::Widgets nlohmann_json::nlohmann_json)
