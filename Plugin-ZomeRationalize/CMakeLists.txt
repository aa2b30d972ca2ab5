# Plugin-ZomeRationalize: seed, live growth, steps (docs/studio.md, "The Rationalize plugin").
# Widgets and script slots only; the engine is libzome's zome::Session / zome::Growth.
if(COMMAND zome_studio_plugin)
  zome_studio_plugin(Plugin-ZomeRationalize
    RationalizePlugin.cc RationalizePlugin.hh
    RationalizeToolbox.cc RationalizeToolbox.hh)
endif()
