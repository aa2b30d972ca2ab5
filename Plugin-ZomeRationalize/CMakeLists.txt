# Plugin-ZomeRationalize: seed, live growth, steps (docs/studio.md, "The Rationalize plugin").
# Widgets and script slots only; the engine is libzome's zome::Session / zome::Growth.
include(${CMAKE_CURRENT_SOURCE_DIR}/widgets.cmake)  # DebuggerWidget, InspectorWidget (zome_rationalize_widgets)
if(COMMAND zome_studio_plugin)
  zome_studio_plugin(Plugin-ZomeRationalize
    RationalizePlugin.cc RationalizePlugin.hh
    RationalizeToolbox.cc RationalizeToolbox.hh)
  target_link_libraries(Plugin-ZomeRationalize PRIVATE zome_rationalize_widgets)
endif()
