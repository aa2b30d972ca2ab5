# Plugin-ZomeSymmetry: Zome Studio plugin (the symmetry-plane mode (paper §4): pick the plane, align a type-1 Zome plane with it, grow one side and mirror).
# Empty target until its issue lands: the plugin will be a thin Qt plugin over libzome
# (widgets + scriptable slots that fill the same Options structs the CLI uses; no geometry code here).
add_library(Plugin-ZomeSymmetry INTERFACE)
target_link_libraries(Plugin-ZomeSymmetry INTERFACE libzome)
