#pragma once
// The script engine (QJSEngine): every plugin as `name().remove(" ").toLower()`, the host's
// `core` and `viewcontrol`, and the globals print(...), help(name) and Vector(x, y, z).
// A script error is reported as "file:line: message" (stderr and the log).
#include <QJSEngine>
#include <QObject>
#include <QString>

namespace studio {

class Core;
class PluginManager;

class ScriptRunner : public QObject {
  Q_OBJECT
public:
  ScriptRunner(Core& core, QObject& viewControl, PluginManager& plugins, QObject* parent = nullptr);

  /// Runs a script file; false after a script error (already reported) or an unreadable file.
  bool runFile(const QString& path);
  /// Runs script text; `fileName` names it in error messages.
  bool runText(const QString& text, const QString& fileName);
  QJSEngine& engine() { return engine_; }

  /// The text help(name) prints: the object's slots with their descriptions.
  QString helpText(const QString& name) const;

public slots:
  // Called from the script through the hidden `__studio` object.
  void print(QString text);
  void help(QString name);

private:
  void exposeObject(const QString& name, QObject* object);

  QJSEngine engine_;
  Core& core_;
  PluginManager& plugins_;
  QObject& viewControl_;
};

}  // namespace studio
