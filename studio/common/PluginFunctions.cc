#include "studio/common/PluginFunctions.hh"

#include <QPoint>

#include "studio/common/ObjectStore.hh"
#include "studio/common/SurfaceObject.hh"
#include "studio/common/ViewerProxy.hh"
#include "studio/common/ZomeModelObject.hh"

namespace {
studio::ObjectStore* gStore = nullptr;
studio::ViewerProxy* gViewer = nullptr;
}  // namespace

namespace PluginFunctions {

void setObjectStore(studio::ObjectStore* store) { gStore = store; }
void setViewerProxy(studio::ViewerProxy* viewer) { gViewer = viewer; }

studio::ObjectStore* objectStore() { return gStore; }

bool getObject(int id, studio::BaseObject*& object) {
  object = getObject(id);
  return object != nullptr;
}

studio::BaseObject* getObject(int id) { return gStore ? gStore->get(id) : nullptr; }

studio::SurfaceObject* surface(int id) { return dynamic_cast<studio::SurfaceObject*>(getObject(id)); }

studio::ZomeModelObject* zomeModel(int id) { return dynamic_cast<studio::ZomeModelObject*>(getObject(id)); }

std::vector<int> objectIds(DataType type) {
  std::vector<int> out;
  if (!gStore) return out;
  for (int id : gStore->ids())
    if (gStore->get(id)->dataType(type)) out.push_back(id);
  return out;
}

int addObject(std::unique_ptr<studio::BaseObject> object) { return gStore ? gStore->add(std::move(object)) : -1; }

int addZomeModel(zome::ZomeModel model, const QString& name, int sourceSurfaceId) {
  auto object = std::make_unique<studio::ZomeModelObject>();
  object->model = std::move(model);
  object->name = name;
  object->sourceSurfaceId = sourceSurfaceId;
  return addObject(std::move(object));
}

bool deleteObject(int id) { return gStore && gStore->remove(id); }

void objectChanged(int id) {
  if (gStore) gStore->notifyChanged(id);
}

studio::ViewerProxy* viewer() { return gViewer; }

void updateView() {
  if (gViewer) gViewer->updateView();
}

void viewAll() {
  if (gViewer) gViewer->viewAll();
}

studio::ActionMode actionMode() { return gViewer ? gViewer->actionMode() : studio::ActionMode::Move; }

void setActionMode(studio::ActionMode mode) {
  if (gViewer) gViewer->setActionMode(mode);
}

std::string pickMode() { return gViewer ? gViewer->pickMode() : std::string(); }

void setPickMode(const std::string& mode) {
  if (gViewer) gViewer->setPickMode(mode);
}

studio::PickResult pick(const QPoint& point) { return gViewer ? gViewer->pick(point) : studio::PickResult{}; }

}  // namespace PluginFunctions
