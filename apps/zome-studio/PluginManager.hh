#pragma once
// Loads the plugins (QPluginLoader over <build>/plugins and $ZOME_STUDIO_PLUGIN_PATH), connects
// their interface signals to the host by name (only those each plugin declares), and calls
// initializePlugin() then pluginsInitialized(). In batch mode only plugins with a
// noguiSupported() slot stay loaded (OpenFlipper's rule).
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <QIcon>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QStringList>

#include "studio/BasePlugin/LoggingInterface.hh"
#include "studio/common/DataTypes.hh"

class QMouseEvent;
class QWheelEvent;
class QWidget;

namespace studio {

class ObjectStore;

struct SlotDescription {
  QString slot;  ///< "saveVZome(int,QString)" as given
  QString description;
  QStringList parameters, parameterDescriptions;
};

struct PluginInfo {
  QObject* plugin = nullptr;
  QString name;         ///< BaseInterface::name()
  QString rpcName;      ///< name().remove(" ").toLower(): the script object
  QString description;
  QString path;         ///< the library file
  std::vector<SlotDescription> slotDescriptions;
};

class PluginManager : public QObject {
  Q_OBJECT
public:
  PluginManager(ObjectStore& store, bool batch, QObject* parent = nullptr);
  /// Deletes the toolbox widgets no window took (batch mode).
  ~PluginManager() override;

  /// Folders searched, in order: $ZOME_STUDIO_PLUGIN_PATH (':'-separated), then <build>/plugins.
  static QStringList pluginFolders();
  /// Loads every plugin of every folder (a plugin name seen twice is loaded once), connects and
  /// initialises them. Problems are logged; a broken plugin never stops the others.
  void loadAll();

  const std::vector<PluginInfo>& plugins() const { return plugins_; }
  const PluginInfo* find(const QString& rpcName) const;

  /// Save filters of every file plugin that supports `type`.
  QStringList saveFilters(DataType type) const;
  /// The file plugin that saves `path` (by its filters' patterns) for objects of `type`.
  QObject* filePluginFor(DataType type, const QString& path) const;

  // ---- host → plugins (each call only where the plugin has the slot)
  void notifyFileOpened(int id);
  void notifyObjectUpdated(int id);
  void notifyObjectDeleted(int id);
  void notifyAllCleared();
  void notifyViewChanged();
  void notifyPickModeChanged(const std::string& mode);
  void sendMouseEvent(QMouseEvent* event);
  void sendWheelEvent(QWheelEvent* event, const std::string& mode);
  void notifyJobCanceled(const QString& jobId);

  /// Pick modes plugins registered (addPickMode), in order; hidden ones are not listed.
  const std::vector<std::string>& pickModes() const { return pickModes_; }
  /// A toolbox a plugin added (addToolbox), kept so a window made after loadAll() shows it too.
  struct Toolbox {
    QString pluginName, name;
    QPointer<QWidget> widget;
  };
  const std::vector<Toolbox>& toolboxes() const { return toolboxes_; }

signals:
  void toolboxAdded(QString pluginName, QString name, QWidget* widget);
  void pickModeAdded(QString mode);
  void viewUpdateRequested();
  void statusMessage(QString message, int timeout);
  void jobStarted(QString jobId, QString description, int min, int max);
  void jobStateChanged(QString jobId, int value);
  void jobFinished(QString jobId);

private slots:
  // Plugin signals arrive here; sender() tells which plugin.
  void slotLog(Logtype type, QString message);
  void slotLog(QString message);
  void slotUpdateView();
  void slotUpdatedObject(int id);
  void slotSetSlotDescription(QString slot, QString description, QStringList parameters, QStringList descriptions);
  void slotAddToolbox(QString name, QWidget* widget);
  void slotAddToolbox(QString name, QWidget* widget, QIcon* icon);
  void slotAddPickMode(const std::string& mode);
  void slotAddHiddenPickMode(const std::string& mode);
  void slotStartJob(QString jobId, QString description, int min, int max, bool blocking);
  void slotSetJobState(QString jobId, int value);
  void slotFinishJob(QString jobId);
  void slotShowStatusMessage(QString message, int timeout);
  void slotScriptInfo(QString call);
  void slotSave(int id, QString filename);
  void slotDeleteObject(int id);
  void slotDeleteAllObjects();
  void slotLoad(QString filename, DataType type, int& id);

public:
  /// Set by the host: how plugins' load/save signals are served.
  std::function<int(const QString&)> loadHandler;
  std::function<bool(int, const QString&)> saveHandler;

private:
  void connectPlugin(QObject* plugin);
  PluginInfo* infoFor(QObject* plugin);
  QString senderName();

  ObjectStore& store_;
  bool batch_;
  std::vector<PluginInfo> plugins_;
  std::vector<std::string> pickModes_;
  std::vector<Toolbox> toolboxes_;  // widgets owned by the window's toolbox dock once shown
};

}  // namespace studio
