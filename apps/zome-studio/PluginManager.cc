#include "PluginManager.hh"

#include <algorithm>

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QMetaMethod>
#include <QPluginLoader>
#include <QRegularExpression>
#include <QWidget>

#include "Logger.hh"
#include "studio/BasePlugin/BaseInterface.hh"
#include "studio/BasePlugin/FileInterface.hh"
#include "studio/common/ObjectStore.hh"

namespace studio {

namespace {

bool hasSignal(QObject* o, const char* signature) {
  return o->metaObject()->indexOfSignal(QMetaObject::normalizedSignature(signature).constData()) >= 0;
}
bool hasSlot(QObject* o, const char* signature) {
  return o->metaObject()->indexOfMethod(QMetaObject::normalizedSignature(signature).constData()) >= 0;
}

// The patterns of one filter "vZome (*.vZome *.vzome)" → {"*.vZome", "*.vzome"}.
QStringList filterPatterns(const QString& filter) {
  const int open = filter.indexOf('('), close = filter.lastIndexOf(')');
  if (open < 0 || close < open) return {};
  return filter.mid(open + 1, close - open - 1).split(' ', Qt::SkipEmptyParts);
}

}  // namespace

PluginManager::PluginManager(ObjectStore& store, bool batch, QObject* parent)
    : QObject(parent), store_(store), batch_(batch) {
  qRegisterMetaType<Logtype>("Logtype");
}

PluginManager::~PluginManager() {
  for (const Toolbox& t : toolboxes_)
    if (t.widget && !t.widget->parent()) delete t.widget.data();
}

QStringList PluginManager::pluginFolders() {
  QStringList folders;
  const QString env = qEnvironmentVariable("ZOME_STUDIO_PLUGIN_PATH");
  for (const QString& f : env.split(':', Qt::SkipEmptyParts)) folders << f;
  // <build>/bin/zome-studio → <build>/plugins; then the folder CMake built them into.
  folders << QDir(QCoreApplication::applicationDirPath()).absoluteFilePath("../plugins");
  folders << QStringLiteral(ZOME_STUDIO_PLUGIN_DIR);
  QStringList unique;
  for (const QString& f : folders) {
    const QString canonical = QFileInfo(f).canonicalFilePath();
    if (!canonical.isEmpty() && !unique.contains(canonical)) unique << canonical;
  }
  return unique;
}

void PluginManager::loadAll() {
  QStringList seenNames;
  for (const QString& folder : pluginFolders()) {
    const QDir dir(folder);
    for (const QString& file : dir.entryList({"*.so", "*.dylib", "*.dll"}, QDir::Files, QDir::Name)) {
      const QString path = dir.absoluteFilePath(file);
      QPluginLoader loader(path);
      QObject* instance = loader.instance();
      if (!instance) {
        hostLog(LOGWARN, QString("plugin %1 not loaded: %2").arg(path, loader.errorString()));
        continue;
      }
      auto* base = qobject_cast<BaseInterface*>(instance);
      if (!base) {
        hostLog(LOGWARN, QString("%1 is not a Zome Studio plugin (no BaseInterface)").arg(path));
        loader.unload();
        continue;
      }
      const QString name = base->name();
      if (seenNames.contains(name)) {
        hostLog(LOGINFO, QString("plugin %1 from %2 skipped: already loaded").arg(name, path));
        continue;  // the same library may be found twice; never unload a loaded instance
      }
      if (batch_ && !hasSlot(instance, "noguiSupported()")) {
        hostLog(LOGINFO, QString("plugin %1 skipped in batch mode (no noguiSupported())").arg(name));
        loader.unload();
        continue;
      }
      seenNames << name;
      PluginInfo info;
      info.plugin = instance;
      info.name = name;
      info.rpcName = QString(name).remove(' ').toLower();
      info.description = base->description();
      info.path = path;
      plugins_.push_back(info);
      connectPlugin(instance);
      hostLog(LOGINFO, QString("loaded plugin %1 (%2)").arg(name, path));
    }
  }
  for (const PluginInfo& p : plugins_)
    if (hasSlot(p.plugin, "initializePlugin()")) QMetaObject::invokeMethod(p.plugin, "initializePlugin", Qt::DirectConnection);
  for (const PluginInfo& p : plugins_)
    if (hasSlot(p.plugin, "pluginsInitialized()"))
      QMetaObject::invokeMethod(p.plugin, "pluginsInitialized", Qt::DirectConnection);
}

void PluginManager::connectPlugin(QObject* p) {
  // Plugin signal → host slot, by name, only where the plugin declares the signal. Direct
  // connections: plugins live on the GUI thread, and load() returns its id by reference.
  struct Link {
    const char* signal;
    const char* slot;
  };
  static const Link links[] = {
      {SIGNAL(log(Logtype, QString)), SLOT(slotLog(Logtype, QString))},
      {SIGNAL(log(QString)), SLOT(slotLog(QString))},
      {SIGNAL(updateView()), SLOT(slotUpdateView())},
      {SIGNAL(updatedObject(int)), SLOT(slotUpdatedObject(int))},
      {SIGNAL(setSlotDescription(QString, QString, QStringList, QStringList)),
       SLOT(slotSetSlotDescription(QString, QString, QStringList, QStringList))},
      {SIGNAL(addToolbox(QString, QWidget*)), SLOT(slotAddToolbox(QString, QWidget*))},
      {SIGNAL(addToolbox(QString, QWidget*, QIcon*)), SLOT(slotAddToolbox(QString, QWidget*, QIcon*))},
      {SIGNAL(addPickMode(std::string)), SLOT(slotAddPickMode(std::string))},
      {SIGNAL(addHiddenPickMode(std::string)), SLOT(slotAddHiddenPickMode(std::string))},
      {SIGNAL(startJob(QString, QString, int, int, bool)), SLOT(slotStartJob(QString, QString, int, int, bool))},
      {SIGNAL(setJobState(QString, int)), SLOT(slotSetJobState(QString, int))},
      {SIGNAL(finishJob(QString)), SLOT(slotFinishJob(QString))},
      {SIGNAL(cancelJob(QString)), SLOT(slotFinishJob(QString))},
      {SIGNAL(showStatusMessage(QString, int)), SLOT(slotShowStatusMessage(QString, int))},
      {SIGNAL(scriptInfo(QString)), SLOT(slotScriptInfo(QString))},
      {SIGNAL(save(int, QString)), SLOT(slotSave(int, QString))},
      {SIGNAL(deleteObject(int)), SLOT(slotDeleteObject(int))},
      {SIGNAL(deleteAllObjects()), SLOT(slotDeleteAllObjects())},
      {SIGNAL(load(QString, DataType, int&)), SLOT(slotLoad(QString, DataType, int&))},
  };
  for (const Link& l : links) {
    // SIGNAL() prefixes "2", SLOT() "1"; the meta-object lookup wants the bare signature.
    if (!hasSignal(p, l.signal + 1)) continue;
    if (!connect(p, l.signal, this, l.slot, Qt::DirectConnection))
      hostLog(LOGWARN, QString("cannot connect %1 of plugin %2").arg(l.signal + 1, p->objectName()));
  }
}

PluginInfo* PluginManager::infoFor(QObject* plugin) {
  for (PluginInfo& p : plugins_)
    if (p.plugin == plugin) return &p;
  return nullptr;
}

QString PluginManager::senderName() {
  PluginInfo* info = infoFor(sender());
  return info ? info->name : QStringLiteral("plugin");
}

const PluginInfo* PluginManager::find(const QString& rpcName) const {
  for (const PluginInfo& p : plugins_)
    if (p.rpcName == rpcName || p.name == rpcName) return &p;
  return nullptr;
}

QStringList PluginManager::saveFilters(DataType type) const {
  QStringList out;
  for (const PluginInfo& p : plugins_) {
    auto* file = qobject_cast<FileInterface*>(p.plugin);
    if (!file || !(file->supportedType() & type)) continue;
    for (const QString& f : file->getSaveFilters().split(";;", Qt::SkipEmptyParts)) out << f;
  }
  return out;
}

QObject* PluginManager::filePluginFor(DataType type, const QString& path) const {
  const QString name = QFileInfo(path).fileName();
  for (const PluginInfo& p : plugins_) {
    auto* file = qobject_cast<FileInterface*>(p.plugin);
    if (!file || !(file->supportedType() & type)) continue;
    for (const QString& f : file->getSaveFilters().split(";;", Qt::SkipEmptyParts))
      for (const QString& pattern : filterPatterns(f))
        if (QRegularExpression(QRegularExpression::wildcardToRegularExpression(pattern),
                               QRegularExpression::CaseInsensitiveOption)
                .match(name)
                .hasMatch())
          return p.plugin;
  }
  return nullptr;
}

// ---- host → plugins

void PluginManager::notifyFileOpened(int id) {
  for (const PluginInfo& p : plugins_) {
    if (hasSlot(p.plugin, "fileOpened(int)")) QMetaObject::invokeMethod(p.plugin, "fileOpened", Qt::DirectConnection, Q_ARG(int, id));
    if (hasSlot(p.plugin, "addedEmptyObject(int)"))
      QMetaObject::invokeMethod(p.plugin, "addedEmptyObject", Qt::DirectConnection, Q_ARG(int, id));
  }
}

void PluginManager::notifyObjectUpdated(int id) {
  for (const PluginInfo& p : plugins_)
    if (hasSlot(p.plugin, "slotObjectUpdated(int)"))
      QMetaObject::invokeMethod(p.plugin, "slotObjectUpdated", Qt::DirectConnection, Q_ARG(int, id));
}

void PluginManager::notifyObjectDeleted(int id) {
  for (const PluginInfo& p : plugins_)
    if (hasSlot(p.plugin, "objectDeleted(int)"))
      QMetaObject::invokeMethod(p.plugin, "objectDeleted", Qt::DirectConnection, Q_ARG(int, id));
}

void PluginManager::notifyAllCleared() {
  for (const PluginInfo& p : plugins_)
    if (hasSlot(p.plugin, "slotAllCleared()")) QMetaObject::invokeMethod(p.plugin, "slotAllCleared", Qt::DirectConnection);
}

void PluginManager::notifyViewChanged() {
  for (const PluginInfo& p : plugins_)
    if (hasSlot(p.plugin, "slotViewChanged()")) QMetaObject::invokeMethod(p.plugin, "slotViewChanged", Qt::DirectConnection);
}

void PluginManager::notifyPickModeChanged(const std::string& mode) {
  for (const PluginInfo& p : plugins_)
    if (hasSlot(p.plugin, "slotPickModeChanged(std::string)"))
      QMetaObject::invokeMethod(p.plugin, "slotPickModeChanged", Qt::DirectConnection, Q_ARG(std::string, mode));
}

void PluginManager::sendMouseEvent(QMouseEvent* event) {
  for (const PluginInfo& p : plugins_)
    if (hasSlot(p.plugin, "slotMouseEvent(QMouseEvent*)"))
      QMetaObject::invokeMethod(p.plugin, "slotMouseEvent", Qt::DirectConnection, Q_ARG(QMouseEvent*, event));
}

void PluginManager::sendWheelEvent(QWheelEvent* event, const std::string& mode) {
  for (const PluginInfo& p : plugins_)
    if (hasSlot(p.plugin, "slotMouseWheelEvent(QWheelEvent*,std::string)"))
      QMetaObject::invokeMethod(p.plugin, "slotMouseWheelEvent", Qt::DirectConnection, Q_ARG(QWheelEvent*, event),
                                Q_ARG(std::string, mode));
}

void PluginManager::notifyJobCanceled(const QString& jobId) {
  for (const PluginInfo& p : plugins_)
    if (hasSlot(p.plugin, "canceledJob(QString)"))
      QMetaObject::invokeMethod(p.plugin, "canceledJob", Qt::DirectConnection, Q_ARG(QString, jobId));
}

// ---- plugins → host

void PluginManager::slotLog(Logtype type, QString message) { Logger::instance().log(type, senderName(), message); }
void PluginManager::slotLog(QString message) { Logger::instance().log(LOGOUT, senderName(), message); }
void PluginManager::slotUpdateView() { emit viewUpdateRequested(); }
void PluginManager::slotUpdatedObject(int id) {
  store_.notifyChanged(id);  // the viewer re-draws it; the host forwards objectChanged to plugins
}

void PluginManager::slotSetSlotDescription(QString slot, QString description, QStringList parameters,
                                           QStringList descriptions) {
  PluginInfo* info = infoFor(sender());
  if (!info) return;
  if (parameters.size() != descriptions.size())
    hostLog(LOGWARN, QString("%1: setSlotDescription(%2): %3 parameters but %4 descriptions")
                         .arg(info->name, slot)
                         .arg(parameters.size())
                         .arg(descriptions.size()));
  info->slotDescriptions.push_back({slot, description, parameters, descriptions});
}

void PluginManager::slotAddToolbox(QString name, QWidget* widget) {
  toolboxes_.push_back({senderName(), name, widget});
  emit toolboxAdded(senderName(), name, widget);
}
void PluginManager::slotAddToolbox(QString name, QWidget* widget, QIcon*) { slotAddToolbox(name, widget); }

void PluginManager::slotAddPickMode(const std::string& mode) {
  if (std::find(pickModes_.begin(), pickModes_.end(), mode) == pickModes_.end()) pickModes_.push_back(mode);
  emit pickModeAdded(QString::fromStdString(mode));
}
void PluginManager::slotAddHiddenPickMode(const std::string&) {}  // selectable by name only (setPickMode)

void PluginManager::slotStartJob(QString jobId, QString description, int min, int max, bool) {
  emit jobStarted(jobId, description, min, max);
}
void PluginManager::slotSetJobState(QString jobId, int value) { emit jobStateChanged(jobId, value); }
void PluginManager::slotFinishJob(QString jobId) { emit jobFinished(jobId); }
void PluginManager::slotShowStatusMessage(QString message, int timeout) { emit statusMessage(message, timeout); }
void PluginManager::slotScriptInfo(QString call) { Logger::instance().log(LOGSTATUS, senderName(), "script: " + call); }

void PluginManager::slotSave(int id, QString filename) {
  if (saveHandler) saveHandler(id, filename);
}
void PluginManager::slotDeleteObject(int id) { store_.remove(id); }
void PluginManager::slotDeleteAllObjects() { store_.clear(); }
void PluginManager::slotLoad(QString filename, DataType, int& id) { id = loadHandler ? loadHandler(filename) : -1; }

}  // namespace studio
