# Plugin-ZomeExport: Zome Studio's file plugin for Zome models: one save filter per format of
# libzome's export table (zome/io/exporters.hpp), the parts-list toolbox, and script slots.
zome_studio_plugin(Plugin-ZomeExport ExportPlugin.cc ExportPlugin.hh ExportToolbox.cc ExportToolbox.hh)
