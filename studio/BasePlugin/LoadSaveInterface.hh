#pragma once
/// @file LoadSaveInterface.hh
/// Asking the host to load, save or delete objects, and hearing about it (OpenFlipper's
/// LoadSaveInterface). The host answers the signals synchronously (direct connections), so `id`
/// is set when emit returns (-1 on failure, with a log line).
#include <QString>
#include <QtPlugin>

#include "studio/common/DataTypes.hh"

class LoadSaveInterface {
public:
  virtual ~LoadSaveInterface() {}

signals:
  /// Load a file as an object of `type` (DATA_ALL: by extension); `id` receives the new id.
  virtual void load(QString /*filename*/, DataType /*type*/, int& /*id*/) {}
  /// Save the object through the file plugin whose filters match the extension.
  virtual void save(int /*id*/, QString /*filename*/) {}
  virtual void deleteObject(int /*id*/) {}
  virtual void deleteAllObjects() {}

private slots:
  /// An object was loaded from a file (by any plugin or the host).
  virtual void fileOpened(int /*id*/) {}
  /// An object was added (loaded or created).
  virtual void addedEmptyObject(int /*id*/) {}
  /// An object is gone.
  virtual void objectDeleted(int /*id*/) {}
};

Q_DECLARE_INTERFACE(LoadSaveInterface, "OpenFlipper.LoadSaveInterface/1.1")
