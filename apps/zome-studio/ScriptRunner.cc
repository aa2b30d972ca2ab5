#include "ScriptRunner.hh"

#include <QFile>
#include <QFileInfo>
#include <QMetaMethod>
#include <QQmlEngine>
#include <QTextStream>

#include "Core.hh"
#include "Logger.hh"
#include "PluginManager.hh"

namespace studio {

namespace {

// The public slots of an object's own class (not QObject's), as "name(type,type)".
QStringList publicSlots(const QObject* object) {
  QStringList out;
  const QMetaObject* meta = object->metaObject();
  for (int i = QObject::staticMetaObject.methodCount(); i < meta->methodCount(); ++i) {
    const QMetaMethod m = meta->method(i);
    if ((m.methodType() == QMetaMethod::Slot || m.methodType() == QMetaMethod::Method) && m.access() == QMetaMethod::Public)
      out << QString::fromLatin1(m.methodSignature());
  }
  out.removeDuplicates();
  return out;
}

}  // namespace

ScriptRunner::ScriptRunner(Core& core, QObject& viewControl, PluginManager& plugins, QObject* parent)
    : QObject(parent), core_(core), plugins_(plugins), viewControl_(viewControl) {
  exposeObject(QStringLiteral("__studio"), this);
  exposeObject(QStringLiteral("core"), &core_);
  exposeObject(QStringLiteral("viewcontrol"), &viewControl_);
  for (const PluginInfo& p : plugins_.plugins()) exposeObject(p.rpcName, p.plugin);
  // print() joins its arguments like OpenFlipper's; Vector() builds the [x, y, z] arrays that
  // vector parameters take (QJSEngine has no Vector type).
  engine_.evaluate(QStringLiteral(
      "function print() { __studio.print(Array.prototype.map.call(arguments, String).join(' ')); }\n"
      "function help(name) { __studio.help(name === undefined ? '' : String(name)); }\n"
      "function Vector(x, y, z) { return [Number(x), Number(y), Number(z)]; }\n"));
  connect(&core_, &Core::exitRequestedSignal, this, [this] { engine_.setInterrupted(true); });
}

void ScriptRunner::exposeObject(const QString& name, QObject* object) {
  // The engine must never delete the host's objects or the plugins.
  QQmlEngine::setObjectOwnership(object, QQmlEngine::CppOwnership);
  engine_.globalObject().setProperty(name, engine_.newQObject(object));
}

bool ScriptRunner::runFile(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
    Logger::instance().scriptError(QString("%1: cannot read script: %2").arg(path, file.errorString()));
    return false;
  }
  const QString text = QTextStream(&file).readAll();
  hostLog(LOGINFO, "running script " + path);
  return runText(text, path);
}

bool ScriptRunner::runText(const QString& text, const QString& fileName) {
  engine_.setInterrupted(false);
  const QJSValue result = engine_.evaluate(text, fileName, 1);
  if (core_.exitRequested()) return true;  // exitApplication() interrupted the script on purpose
  if (!result.isError()) return true;
  const int line = result.property(QStringLiteral("lineNumber")).toInt();
  Logger::instance().scriptError(QString("%1:%2: %3").arg(fileName).arg(line).arg(result.toString()));
  return false;
}

void ScriptRunner::print(QString text) { Logger::instance().log(LOGOUT, QStringLiteral("Script"), text); }

QString ScriptRunner::helpText(const QString& name) const {
  QStringList lines;
  if (name.isEmpty()) {
    lines << "Script objects: core, viewcontrol";
    for (const PluginInfo& p : plugins_.plugins()) lines << QString("  %1 - %2").arg(p.rpcName, p.description);
    lines << "help(\"name\") lists an object's functions.";
    return lines.join('\n');
  }
  const QObject* object = nullptr;
  const PluginInfo* info = plugins_.find(name);
  if (info) object = info->plugin;
  else if (name == "core") object = &core_;
  else if (name == "viewcontrol") object = &viewControl_;
  if (!object) return QString("help: no script object '%1' (help() lists them)").arg(name);
  const QString rpc = info ? info->rpcName : name;
  for (const QString& signature : publicSlots(object)) {
    QString line = rpc + "." + signature;
    if (info) {
      const QString slotName = signature.left(signature.indexOf('('));
      for (const SlotDescription& d : info->slotDescriptions) {
        const QString describedName = d.slot.left(d.slot.indexOf('('));
        if (d.slot != signature && describedName != slotName) continue;
        line += "\n    " + d.description;
        for (int i = 0; i < d.parameters.size(); ++i)
          line += QString("\n    %1: %2").arg(d.parameters[i], i < d.parameterDescriptions.size() ? d.parameterDescriptions[i] : QString());
        break;
      }
    }
    lines << line;
  }
  return lines.join('\n');
}

void ScriptRunner::help(QString name) { Logger::instance().log(LOGOUT, QStringLiteral("Script"), helpText(name)); }

}  // namespace studio
