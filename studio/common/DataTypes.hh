#pragma once
/// @file DataTypes.hh
/// The object types a plugin can ask for (OpenFlipper's DataType, reduced to what Zome Studio
/// holds). Header-only so that studio/BasePlugin can use it without linking studio_common.
#include <QMetaType>

/// A bit set of object kinds (OpenFlipper: class DataType; here a plain bit mask).
using DataType = unsigned int;
constexpr DataType DATA_UNKNOWN = 0;
constexpr DataType DATA_SURFACE = 1u << 0;     ///< a studio::SurfaceObject (triangle mesh)
constexpr DataType DATA_ZOME_MODEL = 1u << 1;  ///< a studio::ZomeModelObject
constexpr DataType DATA_ALL = ~0u;
