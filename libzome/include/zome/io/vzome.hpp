#pragma once
/// @file vzome.hpp
/// Export to vZome (https://vzome.com): a .vZome document whose edit history, replayed by
/// vZome's loader, builds exactly the model's balls, struts and panels.
///
/// The document (details and the vZome sources relied on in docs/export.md):
///   <vzome:vZome xmlns:vzome="http://xml.vzome.com/vZome/4.0.0/" field="golden">
///     <EditHistory editNumber="N">          N = number of top-level edits, all replayed
///       <DeselectAll/> <SelectManifestation point="0 0 0 0 0 0"/> <Delete/>
///                                            only if the origin is not a node (vZome always
///                                            starts with a ball there)
///       <ShowPoint point="ax bx ay by az bz"/>            one per node, in node order
///       <JoinPointPair start="…" end="…"/>               one per strut (modelStruts order)
///       <DeselectAll/> <SelectManifestation point="…"/>×k <Polygon>…</Polygon>   one per panel
///       <DeselectAll/>
///     </EditHistory>
///   </vzome:vZome>
/// Coordinates are the native lattice coordinates (vZome's orientation and scale: b0 along +x
/// is "2 2 0 0 0 0"); the model's world transform is not applied. No <SymmetrySystem> element,
/// so vZome uses icosahedral symmetry with its standard colours.
#include <string>

#include "zome/model.hpp"

namespace zome::io {

/// The .vZome document of a valid model (calls requireExportable first).
/// @throws zome::InputError naming the first violation if the model is not exportable.
std::string vzomeDocument(const ZomeModel& model);

/// Writes vzomeDocument(model) to `path` atomically.
/// @throws zome::InputError (invalid model, nothing written) or zome::Error (file system).
void writeVZome(const ZomeModel& model, const std::string& path);

}  // namespace zome::io
