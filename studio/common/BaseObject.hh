#pragma once
/// @file BaseObject.hh
/// The base of every object in the ObjectStore (OpenFlipper's BaseObject, reduced): an id
/// (> 0, never reused in a session), a name, the file it came from, visibility and named overlays.
#include <map>

#include <QString>

#include "studio/common/DataTypes.hh"
#include "studio/common/Overlay.hh"

namespace studio {

class BaseObject {
public:
  virtual ~BaseObject() = default;
  int id() const { return id_; }
  virtual DataType dataType() const = 0;
  /// True when this object's type is in the bit set `type` (DATA_SURFACE | DATA_ZOME_MODEL, …).
  bool dataType(DataType type) const { return (dataType() & type) != 0; }

  QString name;      ///< shown in the object list (default: the file's base name)
  QString fileName;  ///< absolute path it was loaded from or last saved to ("" = created)
  bool visible = true;
  /// Overlays by name; each plugin uses its own names ("rationalize/front", "symmetry/plane").
  std::map<QString, Overlay> overlays;

private:
  friend class ObjectStore;
  int id_ = -1;  // set by ObjectStore::add
};

}  // namespace studio
