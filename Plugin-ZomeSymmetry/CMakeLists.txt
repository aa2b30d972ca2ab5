# Plugin-ZomeSymmetry: the symmetry-plane mode (paper §4, docs/symmetry.md) in Zome Studio: fit,
# set or pick the plane of a surface, draw it, its section and the grown model's symmetry chain.
# Widgets and script slots only; the geometry is libzome's (zome/symmetry.hpp).
if(COMMAND zome_studio_plugin)
  zome_studio_plugin(Plugin-ZomeSymmetry SymmetryPlugin.cc SymmetryPlugin.hh)
endif()
