#pragma once
/// @file ScriptInterface.hh
/// Scripting (OpenFlipper's ScriptInterface). Every public slot of every plugin is callable from
/// scripts as `<name().remove(" ").toLower()>.<slot>(...)`; a plugin does not need this interface
/// for that. It is for plugins that record script history (scriptInfo) or run scripts.
/// Zome Studio uses QJSEngine (OpenFlipper: QtScript, deprecated in Qt 5).
#include <QString>
#include <QStringList>
#include <QtPlugin>

class ScriptInterface {
public:
  virtual ~ScriptInterface() {}

signals:
  /// A scriptable action happened, as the script call that repeats it ("zomeexport.saveVZome(1,\"a.vZome\")").
  virtual void scriptInfo(QString /*functionName*/) {}
  /// Run a script text in the host's engine.
  virtual void executeScript(QString /*script*/) {}
  /// Fills the list with every callable "object.slot(...)" signature.
  virtual void getAvailableFunctions(QStringList& /*functions*/) {}

private slots:
  /// Every scriptInfo of every plugin (for a script-history plugin).
  virtual void slotScriptInfo(QString /*pluginName*/, QString /*functionName*/) {}
  virtual void slotExecuteScript(QString /*script*/) {}
  virtual void slotExecuteFileScript(QString /*filename*/) {}
};

Q_DECLARE_INTERFACE(ScriptInterface, "OpenFlipper.ScriptInterface/1.1")
