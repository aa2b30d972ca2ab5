#pragma once
// The `core` script object (OpenFlipper's core slots) and the host's file operations: loading
// surfaces (zome::readSurface) and models (zome::io::readModel), saving through the native
// format or the file plugins, snapshots through the viewer. GUI thread only.
#include <functional>

#include <QObject>
#include <QString>

#include "studio/common/ObjectStore.hh"

namespace studio {

class PluginManager;
class ViewerProxy;

class Core : public QObject {
  Q_OBJECT
public:
  Core(ObjectStore& store, PluginManager& plugins, QObject* parent = nullptr);

  /// How to get a viewer (created on first use in batch mode); may return nullptr (no viewer).
  void setViewerFactory(std::function<ViewerProxy*()> factory) { viewerFactory_ = std::move(factory); }
  ViewerProxy* viewer();
  /// Loads like loadObject; on failure also calls `onError(message)` (the window shows a dialog).
  int openFile(const QString& path, const std::function<void(const QString&)>& onError);
  /// Whether exitApplication() was called.
  bool exitRequested() const { return exitRequested_; }
  /// File-dialog filters for loading (surfaces and models).
  static QString loadFilters();
  /// Save filters for an object: the native format for models, then every file plugin's.
  QString saveFilters(int id) const;

public slots:
  /// Loads a surface (OBJ, OFF, PLY, STL) or a Zome model (.zome.json); returns the new id, or -1
  /// (with an error in the log) if the file cannot be read.
  int loadObject(QString path);
  /// Saves object `id`: a model as .zome.json natively, anything else through the file plugin
  /// whose save filters match the extension. False (and a log line) on failure.
  bool saveObject(int id, QString path);
  /// Id of the object loaded from this file (absolute path or file name), -1 if none.
  int getObjectId(QString fileName);
  /// Deletes the object; false if there is none.
  bool deleteObject(int id);
  /// Deletes every object.
  void clearAll();
  /// Base of the snapshot file names (a trailing .png is dropped); restarts the numbering.
  void snapshotBaseFileName(QString path);
  /// Renders viewer `viewer` (only 0) at width × height (0 = the viewer's size, or the size set by
  /// resizeViewers) into "<base>.<NNN>.png" (NNN = 000, 001, ... per base name); returns the file
  /// name written, "" on failure.
  QString snapshot(int viewer = 0, int width = 0, int height = 0);
  /// Resizes the viewer (in batch mode: the default snapshot size).
  void resizeViewers(int width, int height);
  void updateView();
  /// Ends the application (after the running script statement in batch mode).
  void exitApplication();

signals:
  /// exitApplication() was called (the script runner interrupts the script).
  void exitRequestedSignal();
  /// resizeViewers() (the window resizes its viewer).
  void viewerResizeRequested(int width, int height);

private:
  int load(const QString& path, QString* error);

  ObjectStore& store_;
  PluginManager& plugins_;
  std::function<ViewerProxy*()> viewerFactory_;
  QString snapshotBase_ = QStringLiteral("snapshot");
  int snapshotCounter_ = 0;
  int defaultWidth_ = 0, defaultHeight_ = 0;
  bool exitRequested_ = false;
};

}  // namespace studio
