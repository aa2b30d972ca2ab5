#include "zome/openmesh_gcc_warning.hpp"  // first: silences a GCC 12 false positive in OpenMesh
#include "Core.hh"

#include <exception>

#include <QDir>
#include <QFileInfo>
#include <QImage>

#include "Logger.hh"
#include "PluginManager.hh"
#include "studio/common/PluginFunctions.hh"
#include "studio/common/SurfaceObject.hh"
#include "studio/common/ViewerProxy.hh"
#include "studio/common/ZomeModelObject.hh"
#include "zome/io/model_json.hpp"
#include "zome/mesh_io.hpp"

namespace studio {

namespace {
bool isModelFile(const QString& path) { return path.toLower().endsWith(QLatin1String(".zome.json")); }
bool isSurfaceFile(const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  return suffix == "obj" || suffix == "off" || suffix == "ply" || suffix == "stl";
}
QString baseName(const QString& path) {
  QString name = QFileInfo(path).fileName();
  if (name.toLower().endsWith(QLatin1String(".zome.json"))) name.chop(10);
  return name;
}
}  // namespace

Core::Core(ObjectStore& store, PluginManager& plugins, QObject* parent)
    : QObject(parent), store_(store), plugins_(plugins) {}

ViewerProxy* Core::viewer() { return viewerFactory_ ? viewerFactory_() : nullptr; }

QString Core::loadFilters() {
  return QStringLiteral(
      "Surfaces and Zome models (*.obj *.off *.ply *.stl *.zome.json);;Surfaces (*.obj *.off *.ply *.stl);;"
      "Zome models (*.zome.json);;All files (*)");
}

QString Core::saveFilters(int id) const {
  QStringList filters;
  BaseObject* object = store_.get(id);
  if (!object) return QString();
  if (object->dataType(DATA_ZOME_MODEL)) filters << QStringLiteral("Zome model (*.zome.json)");
  for (const QString& f : plugins_.saveFilters(object->dataType())) filters << f;
  return filters.join(";;");
}

int Core::load(const QString& path, QString* error) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  try {
    if (isModelFile(path)) {
      auto object = std::make_unique<ZomeModelObject>();
      object->model = zome::io::readModel(path.toStdString());
      object->name = baseName(path);
      object->fileName = absolute;
      return store_.add(std::move(object));
    }
    if (isSurfaceFile(path)) {
      auto object = std::make_unique<SurfaceObject>();
      object->mesh = zome::readSurface(path.toStdString());
      object->name = baseName(path);
      object->fileName = absolute;
      return store_.add(std::move(object));
    }
    *error = path + ": unknown file type (expected .obj, .off, .ply, .stl or .zome.json)";
  } catch (const std::exception& e) {
    *error = QString::fromUtf8(e.what());
    if (!error->contains(QFileInfo(path).fileName())) *error = path + ": " + *error;
  }
  return -1;
}

int Core::openFile(const QString& path, const std::function<void(const QString&)>& onError) {
  QString error;
  const int id = load(path, &error);
  if (id < 0) {
    hostLog(LOGERR, "cannot load " + error);
    if (onError) onError(error);
    return -1;
  }
  BaseObject* object = store_.get(id);
  hostLog(LOGINFO, QString("loaded %1 as object %2 (%3)")
                       .arg(path)
                       .arg(id)
                       .arg(object->dataType(DATA_SURFACE) ? "surface" : "Zome model"));
  plugins_.notifyFileOpened(id);
  return id;
}

int Core::loadObject(QString path) { return openFile(path, {}); }

bool Core::saveObject(int id, QString path) {
  BaseObject* object = store_.get(id);
  if (!object) {
    hostLog(LOGERR, QString("saveObject: no object with id %1").arg(id));
    return false;
  }
  if (isModelFile(path)) {
    auto* model = dynamic_cast<ZomeModelObject*>(object);
    if (!model) {
      hostLog(LOGERR, QString("saveObject: object %1 is not a Zome model; .zome.json holds models only").arg(id));
      return false;
    }
    try {
      zome::io::writeModel(model->model, path.toStdString());
    } catch (const std::exception& e) {
      hostLog(LOGERR, QString("saveObject: %1").arg(e.what()));
      return false;
    }
    model->fileName = QFileInfo(path).absoluteFilePath();
    hostLog(LOGINFO, QString("saved object %1 to %2").arg(id).arg(path));
    return true;
  }
  QObject* plugin = plugins_.filePluginFor(object->dataType(), path);
  if (!plugin) {
    hostLog(LOGERR, QString("saveObject: no file plugin saves '%1' for this object type").arg(path));
    return false;
  }
  bool ok = false;
  QMetaObject::invokeMethod(plugin, "saveObject", Qt::DirectConnection, Q_RETURN_ARG(bool, ok), Q_ARG(int, id),
                            Q_ARG(QString, path));
  return ok;
}

int Core::getObjectId(QString fileName) { return store_.findByFileName(fileName); }

bool Core::deleteObject(int id) {
  if (!store_.get(id)) {
    hostLog(LOGWARN, QString("deleteObject: no object with id %1").arg(id));
    return false;
  }
  store_.remove(id);
  return true;
}

void Core::clearAll() { store_.clear(); }

void Core::snapshotBaseFileName(QString path) {
  if (path.toLower().endsWith(QLatin1String(".png"))) path.chop(4);
  snapshotBase_ = path;
  snapshotCounter_ = 0;
}

QString Core::snapshot(int viewerIndex, int width, int height) {
  if (viewerIndex != 0) {
    hostLog(LOGERR, QString("snapshot: there is one viewer (0), not %1").arg(viewerIndex));
    return QString();
  }
  ViewerProxy* v = viewer();
  if (!v) {
    hostLog(LOGERR, "snapshot: no viewer in this session (built without the viewer, or no display)");
    return QString();
  }
  if (width <= 0) width = defaultWidth_;
  if (height <= 0) height = defaultHeight_;
  const QImage image = v->snapshot(width, height);
  if (image.isNull()) {
    hostLog(LOGERR, "snapshot: the viewer could not render (no OpenGL context?)");
    return QString();
  }
  const QString file = QString("%1.%2.png").arg(snapshotBase_).arg(snapshotCounter_, 3, 10, QChar('0'));
  if (!image.save(file, "PNG")) {
    hostLog(LOGERR, "snapshot: cannot write " + file);
    return QString();
  }
  ++snapshotCounter_;
  hostLog(LOGINFO, QString("snapshot %1 (%2 x %3)").arg(file).arg(image.width()).arg(image.height()));
  return file;
}

void Core::resizeViewers(int width, int height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    hostLog(LOGERR, QString("resizeViewers: %1 x %2 is not a size in 1..16384").arg(width).arg(height));
    return;
  }
  defaultWidth_ = width;
  defaultHeight_ = height;
  emit viewerResizeRequested(width, height);
}

void Core::updateView() {
  PluginFunctions::updateView();  // only a viewer that exists (batch mode makes none for this)
}

void Core::exitApplication() {
  exitRequested_ = true;
  emit exitRequestedSignal();
}

}  // namespace studio
