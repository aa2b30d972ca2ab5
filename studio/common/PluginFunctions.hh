#pragma once
/// @file PluginFunctions.hh
/// Free functions for plugins (OpenFlipper's PluginFunctions namespace): the objects of the
/// session and the viewer. GUI thread only. The host installs the store and the viewer proxy at
/// start-up; studio_common is a shared library so host and plugins see the same ones.
#include <memory>
#include <string>
#include <vector>

#include <QString>

#include "studio/common/BaseObject.hh"
#include "studio/common/Picking.hh"

namespace zome {
struct ZomeModel;
}

namespace studio {
class ObjectStore;
class SurfaceObject;
class ViewerProxy;
class ZomeModelObject;
}  // namespace studio

namespace PluginFunctions {

// ---- set by the host
void setObjectStore(studio::ObjectStore* store);
void setViewerProxy(studio::ViewerProxy* viewer);  ///< nullptr = no viewer (batch without display)

// ---- objects
studio::ObjectStore* objectStore();
/// OpenFlipper's form: false (and object = nullptr) when there is no such object.
bool getObject(int id, studio::BaseObject*& object);
studio::BaseObject* getObject(int id);
/// The surface / Zome model with this id, nullptr when there is none of that type.
studio::SurfaceObject* surface(int id);
studio::ZomeModelObject* zomeModel(int id);
/// Ids of every object (creation order), or of those of `type`.
std::vector<int> objectIds(DataType type = DATA_ALL);
/// Adds an object to the store (takes ownership); returns its id.
int addObject(std::unique_ptr<studio::BaseObject> object);
/// Adds a Zome model (e.g. grown from surface `sourceSurfaceId`); returns its id.
int addZomeModel(zome::ZomeModel model, const QString& name, int sourceSurfaceId = -1);
bool deleteObject(int id);
/// Tell the store (and so the viewer and every plugin) that the object changed.
void objectChanged(int id);

// ---- viewer (no-ops / defaults when there is no viewer)
studio::ViewerProxy* viewer();
void updateView();
void viewAll();
studio::ActionMode actionMode();
void setActionMode(studio::ActionMode mode);
std::string pickMode();
void setPickMode(const std::string& mode);
/// The element under a point of the viewer widget (PickResult::hit() false without a viewer).
studio::PickResult pick(const QPoint& point);

}  // namespace PluginFunctions
