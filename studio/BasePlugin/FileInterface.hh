#pragma once
/// @file FileInterface.hh
/// A file plugin (OpenFlipper's FileInterface): the object types it reads/writes and its file
/// dialog filters ("vZome (*.vZome);;Parts list (*.csv)"). File > Save offers the save filters of
/// every file plugin whose supportedType() includes the object's type, and calls saveObject().
/// Surfaces and .zome.json models are read by the host itself (libzome's readers), so a file
/// plugin may leave getLoadFilters() empty.
#include <QString>
#include <QWidget>
#include <QtPlugin>

#include "studio/common/DataTypes.hh"

class FileInterface {
public:
  virtual ~FileInterface() {}
  /// Object kinds this plugin can load or save (a DataType bit set).
  virtual DataType supportedType() = 0;
  /// Qt file-dialog filters for loading ("" = none).
  virtual QString getLoadFilters() = 0;
  /// Qt file-dialog filters for saving, separated by ";;".
  virtual QString getSaveFilters() = 0;
  /// Extra widgets for the dialogs (nullptr = none).
  virtual QWidget* saveOptionsWidget(QString /*currentFilter*/) = 0;
  virtual QWidget* loadOptionsWidget(QString /*currentFilter*/) = 0;

public slots:
  /// Load a file; returns the new object id or -1.
  virtual int loadObject(QString /*filename*/) { return -1; }
  /// Save object `id` to `filename` (format from the extension); false + a log line on failure.
  virtual bool saveObject(int /*id*/, QString /*filename*/) = 0;

signals:
  virtual void openedFile(int /*id*/) {}
};

Q_DECLARE_INTERFACE(FileInterface, "OpenFlipper.FileInterface/1.2")
