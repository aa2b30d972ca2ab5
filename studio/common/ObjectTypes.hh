#pragma once
/// @file ObjectTypes.hh
/// Every object type of Zome Studio in one include. Headers that only pass objects around include
/// BaseObject.hh (or forward-declare) instead: this one pulls in OpenMesh and nlohmann::json.
#include "studio/common/BaseObject.hh"
#include "studio/common/DataTypes.hh"
#include "studio/common/Overlay.hh"
#include "studio/common/SurfaceObject.hh"
#include "studio/common/ZomeModelObject.hh"
