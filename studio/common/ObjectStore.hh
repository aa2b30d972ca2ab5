#pragma once
/// @file ObjectStore.hh
/// Every object of the session, owned by the host and used on the GUI thread only (a worker
/// thread reports through events and never touches objects). Ids start at 1 and are never
/// reused in a session, so a script or plugin holding an old id gets "no such object", not a
/// different object.
#include <map>
#include <memory>
#include <vector>

#include <QObject>
#include <QString>

#include "studio/common/BaseObject.hh"

namespace studio {

class ObjectStore : public QObject {
  Q_OBJECT
public:
  explicit ObjectStore(QObject* parent = nullptr);
  ~ObjectStore() override;

  /// Takes ownership, assigns the next id, emits objectAdded(id); returns the id.
  int add(std::unique_ptr<BaseObject> object);
  /// nullptr when there is no such object.
  BaseObject* get(int id) const;
  template <class T>
  T* get(int id) const {
    return dynamic_cast<T*>(get(id));
  }
  /// Deletes the object; emits objectRemoved(id) first. False when there is no such object.
  bool remove(int id);
  /// Deletes every object; emits allCleared(). Ids are not reused afterwards either.
  void clear();
  /// Ids in creation order.
  std::vector<int> ids() const;
  int size() const { return static_cast<int>(objects_.size()); }
  /// The first object whose fileName (absolute) or base name equals `fileName`; -1 if none.
  int findByFileName(const QString& fileName) const;
  /// Emits objectChanged(id) after a plugin changed the object (geometry, colours, overlays).
  void notifyChanged(int id);

signals:
  void objectAdded(int id);
  void objectChanged(int id);
  /// Emitted while the object still exists (receivers may read it one last time).
  void objectRemoved(int id);
  void allCleared();

private:
  std::map<int, std::unique_ptr<BaseObject>> objects_;
  int nextId_ = 1;
};

}  // namespace studio
