# Plugin-ZomeRationalize: Zome Studio plugin (the live-growth toolbox: pick a start vertex, set GrowOptions, watch the Grower's events (segment chosen, fill committed, deadlock, repair), step through fills).
# Empty target until its issue lands: the plugin will be a thin Qt plugin over libzome
# (widgets + scriptable slots that fill the same Options structs the CLI uses; no geometry code here).
add_library(Plugin-ZomeRationalize INTERFACE)
target_link_libraries(Plugin-ZomeRationalize INTERFACE libzome)
include(${CMAKE_CURRENT_SOURCE_DIR}/widgets.cmake)  # DebuggerWidget, InspectorWidget
