#pragma once
/// @file StatusbarInterface.hh
/// Messages and widgets in the main window's status bar (OpenFlipper's StatusbarInterface).
#include <QString>
#include <QWidget>
#include <QtPlugin>

class StatusbarInterface {
public:
  virtual ~StatusbarInterface() {}

signals:
  /// Show a message (timeout in ms, 0 = until replaced).
  virtual void showStatusMessage(QString /*message*/, int /*timeout*/ = 0) {}
  virtual void clearStatusMessage() {}
  virtual void addWidgetToStatusbar(QWidget* /*widget*/) {}
};

Q_DECLARE_INTERFACE(StatusbarInterface, "OpenFlipper.StatusbarInterface/1.0")
