#pragma once
// Plugin-ZomeExport: saves Zome models in every format of libzome's export table (the same table
// `zome export` reads, so the two cannot drift apart), and shows the parts list at a chosen real
// size. Script object `zomeexport`. No geometry here: every file is written by libzome.
#include <QObject>
#include <QPointer>
#include <QString>

#include "studio/BasePlugin/BaseInterface.hh"
#include "studio/BasePlugin/FileInterface.hh"
#include "studio/BasePlugin/LoggingInterface.hh"
#include "studio/BasePlugin/ScriptInterface.hh"
#include "studio/BasePlugin/ToolboxInterface.hh"

class ExportToolbox;

// LoadSaveInterface is not implemented: its save(int, QString) signal would clash with the
// script slot save(int, QString) this plugin is asked to provide; the host's File > Save reaches
// the plugin through FileInterface::saveObject instead.
class ExportPlugin : public QObject,
                     BaseInterface,
                     FileInterface,
                     ToolboxInterface,
                     LoggingInterface,
                     ScriptInterface {
  Q_OBJECT
  Q_INTERFACES(BaseInterface FileInterface ToolboxInterface LoggingInterface ScriptInterface)
  Q_PLUGIN_METADATA(IID "org.libzome.ZomeStudio.Plugins.Plugin-ZomeExport")

signals:
  // BaseInterface
  void updateView();
  void updatedObject(int objectId);
  void setSlotDescription(QString slotName, QString slotDescription, QStringList parameters, QStringList descriptions);
  // LoggingInterface
  void log(Logtype type, QString message);
  void log(QString message);
  // ToolboxInterface
  void addToolbox(QString name, QWidget* widget);
  // ScriptInterface
  void scriptInfo(QString functionName);
  // FileInterface
  void openedFile(int id);

public:
  QString name() override { return QStringLiteral("ZomeExport"); }
  QString description() override {
    return QStringLiteral("Saves Zome models (vZome, meshes, solids, parts list, build sheet, SVG); parts-list toolbox");
  }
  // FileInterface
  DataType supportedType() override { return DATA_ZOME_MODEL; }
  QString getLoadFilters() override { return QString(); }
  QString getSaveFilters() override;
  QWidget* saveOptionsWidget(QString) override { return nullptr; }
  QWidget* loadOptionsWidget(QString) override { return nullptr; }

public slots:
  /// FileInterface: save(id, path).
  bool saveObject(int id, QString path) override;
  /// Writes model `id` as a vZome document (byte-identical to `zome export --vzome`).
  bool saveVZome(int id, QString path);
  /// Writes the parts list of model `id`: JSON if `path` ends in .json, CSV otherwise (as --bom).
  bool saveBom(int id, QString path);
  /// Writes model `id` in the format the extension names (the export table's extensions;
  /// .struts.obj: balls and struts as solids).
  bool save(int id, QString path);
  /// Writes model `id` in the export format `key` names ("vzome", "obj", "struts-obj", ...: the
  /// keys of zome::io::exportFormats(), as `zome export --<key>`), whatever the extension.
  bool saveFormat(int id, QString key, QString path);
  /// The parts list of model `id` as JSON text (the file `zome export --bom-json` writes); "" on error.
  QString partsList(int id);
  /// The factor that scales every part so model `id` measures `size` ("1.4m", "80cm", "30in")
  /// along `axis` ("height" or "width"); 0 (and an error in the log) when it cannot.
  double partsScale(int id, QString axis, QString size);

  QString version() override { return QStringLiteral("1.0"); }
  void noguiSupported() {}

private slots:
  void initializePlugin() override;
  void pluginsInitialized() override;
  void slotObjectUpdated(int id) override;
  void slotAllCleared() override;
  void fileOpened(int id);
  void objectDeleted(int id);

private:
  /// The one code path of every save: format by key ("" = by extension).
  bool write(int id, const QString& path, const QString& formatKey, const QString& call);

  QPointer<ExportToolbox> toolbox_;
};
