#include "ExportPlugin.hh"

#include <exception>

#include <QApplication>
#include <QFileInfo>

#include "ExportToolbox.hh"
#include "studio/common/PluginFunctions.hh"
#include "studio/common/ZomeModelObject.hh"
#include "zome/io/bom.hpp"
#include "zome/io/exporters.hpp"
#include "zome/io/physical.hpp"

namespace {

QString quoted(const QString& s) { return "\"" + QString(s).replace("\\", "\\\\").replace("\"", "\\\"") + "\""; }

// "vZome (*.vzome)" from a table entry: the filter name and every extension.
QString filterFor(const zome::io::ExportFormat& f) {
  QStringList patterns;
  for (const std::string& e : f.extensions) patterns << "*" + QString::fromStdString(e);
  return QString("%1 (%2)").arg(QString::fromStdString(f.filterName), patterns.join(' '));
}

// The registry's keys / extensions, for messages.
QString knownKeys() {
  QStringList keys;
  for (const zome::io::ExportFormat& f : zome::io::exportFormats()) keys << QString::fromStdString(f.key);
  return keys.join(", ");
}
QString knownExtensions() {
  QStringList extensions;
  for (const zome::io::ExportFormat& f : zome::io::exportFormats())
    for (const std::string& e : f.extensions)
      if (!extensions.contains(QString::fromStdString(e))) extensions << QString::fromStdString(e);
  return extensions.join(' ');
}

}  // namespace

void ExportPlugin::initializePlugin() {}

void ExportPlugin::pluginsInitialized() {
  emit setSlotDescription("saveVZome(int,QString)", "Write a Zome model as a vZome document (as zome export --vzome)",
                          {"id", "path"}, {"id of a Zome model object", "output file (.vZome)"});
  emit setSlotDescription("saveBom(int,QString)", "Write the parts list (JSON if the path ends in .json, CSV otherwise)",
                          {"id", "path"}, {"id of a Zome model object", "output file (.csv or .json)"});
  emit setSlotDescription("save(int,QString)",
                          "Write a Zome model in the format its extension names (" + knownExtensions() + ")",
                          {"id", "path"}, {"id of a Zome model object", "output file"});
  emit setSlotDescription("saveFormat(int,QString,QString)",
                          "Write a Zome model in the export format `key` names, whatever the extension (as zome export --<key>)",
                          {"id", "key", "path"}, {"id of a Zome model object", "format: " + knownKeys(), "output file"});
  emit setSlotDescription("saveObject(int,QString)", "FileInterface: the same as save(id, path)", {"id", "path"},
                          {"id of a Zome model object", "output file"});
  emit setSlotDescription("partsList(int)", "The parts list as JSON text (balls, struts per kind, panels, totals, dimensions)",
                          {"id"}, {"id of a Zome model object"});
  emit setSlotDescription("partsScale(int,QString,QString)",
                          "Factor that scales every part so the model measures `size` along `axis`",
                          {"id", "axis", "size"}, {"id of a Zome model object", "\"height\" (world Y) or \"width\" (world X)",
                                                   "length with a unit: 1.4m, 80cm, 30in"});
  // The toolbox needs a QApplication (the host always makes one; a QCoreApplication test does not).
  if (qobject_cast<QApplication*>(QCoreApplication::instance())) {
    toolbox_ = new ExportToolbox(this);
    emit addToolbox(QStringLiteral("Zome export"), toolbox_);
  }
}

QString ExportPlugin::getSaveFilters() {
  // One filter per table entry (struts as solids by their .struts.obj); the CSV parts list offers
  // .csv only (.json is the JSON parts list).
  QStringList filters;
  for (const zome::io::ExportFormat& f : zome::io::exportFormats())
    filters << (f.key == "bom" ? QString("%1 (*.csv)").arg(QString::fromStdString(f.filterName)) : filterFor(f));
  return filters.join(";;");
}

bool ExportPlugin::write(int id, const QString& path, const QString& formatKey, const QString& call) {
  studio::ZomeModelObject* object = PluginFunctions::zomeModel(id);
  if (!object) {
    emit log(LOGERR, QString("%1: no Zome model with id %2").arg(call).arg(id));
    return false;
  }
  const zome::io::ExportFormat* format = formatKey.isEmpty() ? zome::io::exportFormatForPath(path.toStdString())
                                                             : zome::io::findExportFormat(formatKey.toStdString());
  if (!format) {
    if (!formatKey.isEmpty())
      emit log(LOGERR, QString("%1: no export format '%2' (known: %3)").arg(call, formatKey, knownKeys()));
    else
      emit log(LOGERR, QString("%1: no export format for '%2' (extensions: %3)").arg(call, path, knownExtensions()));
    return false;
  }
  try {
    zome::io::ExportOptions options;
    options.sheet.title = object->name.toStdString();
    options.validate();
    format->write(object->model, path.toStdString(), options);
    const zome::io::PartsList parts = zome::io::partsList(object->model);
    emit log(LOGINFO, QString::fromStdString(zome::io::writtenMessage(*format, path.toStdString(), parts, options)));
  } catch (const std::exception& e) {
    emit log(LOGERR, QString("%1: %2").arg(call, e.what()));
    return false;
  }
  if (call.endsWith(".saveFormat"))
    emit scriptInfo(QString("%1(%2, %3, %4)").arg(call).arg(id).arg(quoted(formatKey), quoted(path)));
  else
    emit scriptInfo(QString("%1(%2, %3)").arg(call).arg(id).arg(quoted(path)));
  return true;
}

bool ExportPlugin::saveObject(int id, QString path) { return write(id, path, QString(), "zomeexport.save"); }
bool ExportPlugin::saveVZome(int id, QString path) { return write(id, path, "vzome", "zomeexport.saveVZome"); }
bool ExportPlugin::saveBom(int id, QString path) { return write(id, path, "bom", "zomeexport.saveBom"); }
bool ExportPlugin::save(int id, QString path) { return write(id, path, QString(), "zomeexport.save"); }
bool ExportPlugin::saveFormat(int id, QString key, QString path) {
  if (key.isEmpty()) {
    emit log(LOGERR, QString("zomeexport.saveFormat: no format given (known: %1)").arg(knownKeys()));
    return false;
  }
  return write(id, path, key, "zomeexport.saveFormat");
}

QString ExportPlugin::partsList(int id) {
  studio::ZomeModelObject* object = PluginFunctions::zomeModel(id);
  if (!object) {
    emit log(LOGERR, QString("zomeexport.partsList: no Zome model with id %1").arg(id));
    return QString();
  }
  try {
    return QString::fromStdString(zome::io::partsListJsonText(zome::io::partsList(object->model)));
  } catch (const std::exception& e) {
    emit log(LOGERR, QString("zomeexport.partsList: %1").arg(e.what()));
    return QString();
  }
}

double ExportPlugin::partsScale(int id, QString axis, QString size) {
  studio::ZomeModelObject* object = PluginFunctions::zomeModel(id);
  if (!object) {
    emit log(LOGERR, QString("zomeexport.partsScale: no Zome model with id %1").arg(id));
    return 0;
  }
  if (axis != "height" && axis != "width") {
    emit log(LOGERR, QString("zomeexport.partsScale: axis must be \"height\" or \"width\", got \"%1\"").arg(axis));
    return 0;
  }
  try {
    const double metres = zome::io::parseLengthMetres(size.toStdString(), axis.toStdString());
    return zome::io::partsScaleForSize(zome::io::physicalSize(object->model),
                                       axis == "width" ? zome::io::SizeAxis::Width : zome::io::SizeAxis::Height, metres);
  } catch (const std::exception& e) {
    emit log(LOGERR, QString("zomeexport.partsScale: %1").arg(e.what()));
    return 0;
  }
}

void ExportPlugin::slotObjectUpdated(int id) {
  if (toolbox_) toolbox_->objectChanged(id);
}
void ExportPlugin::slotAllCleared() {
  if (toolbox_) toolbox_->refreshObjects();
}
void ExportPlugin::fileOpened(int id) {
  if (toolbox_) toolbox_->objectChanged(id);
}
void ExportPlugin::objectDeleted(int) {
  if (toolbox_) QMetaObject::invokeMethod(toolbox_, "refreshObjects", Qt::QueuedConnection);
}
