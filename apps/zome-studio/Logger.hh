#pragma once
// The host's one log: plugin and host messages go to the log dock (messageLogged), to the console
// with -c, and in batch mode errors and warnings always go to stderr and print() output to stdout.
#include <QObject>
#include <QString>

#include "studio/BasePlugin/LoggingInterface.hh"

namespace studio {

class Logger : public QObject {
  Q_OBJECT
public:
  static Logger& instance();
  /// -c: every level to the console (stdout; warnings and errors to stderr).
  void setConsole(bool console) { console_ = console; }
  /// Batch mode: print() output and errors reach the console even without -c.
  void setBatch(bool batch) { batch_ = batch; }
  bool batch() const { return batch_; }
  /// Number of LOGERR messages so far (a batch run that logged an error exits non-zero).
  int errorCount() const { return errors_; }

  void log(Logtype type, const QString& source, const QString& message);
  /// A message already formatted for stderr ("file:line: message"), also sent to the dock as LOGERR.
  void scriptError(const QString& text);

signals:
  void messageLogged(Logtype type, QString source, QString message);

private:
  bool console_ = false;
  bool batch_ = false;
  int errors_ = 0;
};

/// Host shorthand: Logger::instance().log(type, "Core", message).
void hostLog(Logtype type, const QString& message);

}  // namespace studio
