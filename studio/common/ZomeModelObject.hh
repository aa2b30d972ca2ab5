#pragma once
/// @file ZomeModelObject.hh
/// A Zome model (exact nodes, panels, transform) as loaded from .zome.json or grown by a plugin.
#include <map>

#include "studio/common/BaseObject.hh"
#include "zome/model.hpp"

namespace studio {

class ZomeModelObject : public BaseObject {
public:
  DataType dataType() const override { return DATA_ZOME_MODEL; }

  zome::ZomeModel model;
  /// Id of the SurfaceObject this model was grown on (-1 = none / unknown).
  int sourceSurfaceId = -1;
  /// Per-panel highlight colours (panel index → colour), drawn instead of the panel colour.
  std::map<int, Rgba> panelHighlight;
};

}  // namespace studio
