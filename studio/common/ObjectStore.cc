#include "studio/common/ObjectStore.hh"

#include <QFileInfo>

namespace studio {

ObjectStore::ObjectStore(QObject* parent) : QObject(parent) {}
ObjectStore::~ObjectStore() = default;

int ObjectStore::add(std::unique_ptr<BaseObject> object) {
  if (!object) return -1;
  const int id = nextId_++;
  object->id_ = id;
  objects_[id] = std::move(object);
  emit objectAdded(id);
  return id;
}

BaseObject* ObjectStore::get(int id) const {
  auto it = objects_.find(id);
  return it == objects_.end() ? nullptr : it->second.get();
}

bool ObjectStore::remove(int id) {
  auto it = objects_.find(id);
  if (it == objects_.end()) return false;
  emit objectRemoved(id);
  objects_.erase(id);  // the slot may have removed others, so look it up again
  return true;
}

void ObjectStore::clear() {
  objects_.clear();
  emit allCleared();
}

std::vector<int> ObjectStore::ids() const {
  std::vector<int> out;
  out.reserve(objects_.size());
  for (const auto& entry : objects_) out.push_back(entry.first);  // std::map: ascending = creation order
  return out;
}

int ObjectStore::findByFileName(const QString& fileName) const {
  const QString absolute = QFileInfo(fileName).absoluteFilePath();
  for (const auto& entry : objects_) {
    const BaseObject& o = *entry.second;
    if (o.fileName.isEmpty()) continue;
    if (o.fileName == absolute || QFileInfo(o.fileName).fileName() == fileName) return entry.first;
  }
  for (const auto& entry : objects_)  // created objects are found by name
    if (entry.second->name == fileName) return entry.first;
  return -1;
}

void ObjectStore::notifyChanged(int id) {
  if (get(id)) emit objectChanged(id);
}

}  // namespace studio
