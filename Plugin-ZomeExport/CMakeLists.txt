# Plugin-ZomeExport: Zome Studio plugin (export of the current model (vZome, OBJ/PLY/OFF, struts, parts list, build sheet) through libzome's writers).
# Empty target until its issue lands: the plugin will be a thin Qt plugin over libzome
# (widgets + scriptable slots that fill the same Options structs the CLI uses; no geometry code here).
add_library(Plugin-ZomeExport INTERFACE)
target_link_libraries(Plugin-ZomeExport INTERFACE libzome)
