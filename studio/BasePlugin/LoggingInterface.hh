#pragma once
/// @file LoggingInterface.hh
/// Messages to the log dock, the console (-c) and, in batch mode, stderr (OpenFlipper's
/// LoggingInterface and its Logtype levels).
#include <QMetaType>
#include <QString>
#include <QtPlugin>

/// Message levels, as OpenFlipper's: status bar text, plain output, information, warning, error.
typedef enum { LOGSTATUS, LOGOUT, LOGINFO, LOGWARN, LOGERR } Logtype;
Q_DECLARE_METATYPE(Logtype)

class LoggingInterface {
public:
  virtual ~LoggingInterface() {}

signals:
  virtual void log(Logtype /*type*/, QString /*message*/) = 0;
  /// The same as log(LOGOUT, message).
  virtual void log(QString /*message*/) = 0;

private slots:
  /// Every message of every plugin (for plugins that collect the log).
  virtual void logOutput(Logtype /*type*/, QString /*message*/) {}
};

Q_DECLARE_INTERFACE(LoggingInterface, "OpenFlipper.LoggingInterface/1.0")
