#pragma once
/// @file KeyInterface.hh
/// Keyboard shortcuts owned by a plugin (OpenFlipper's KeyInterface): register a key with
/// registerKey(); the host calls slotKeyEvent() when it is pressed in the main window.
#include <QKeyEvent>
#include <QString>
#include <QtPlugin>

class KeyInterface {
public:
  virtual ~KeyInterface() {}

signals:
  virtual void registerKey(int /*key*/, Qt::KeyboardModifiers /*modifiers*/, QString /*description*/,
                           bool /*multiUse*/ = false) {}

private slots:
  virtual void slotKeyEvent(QKeyEvent* /*event*/) {}
  virtual void slotKeyReleaseEvent(QKeyEvent* /*event*/) {}
};

Q_DECLARE_INTERFACE(KeyInterface, "OpenFlipper.KeyInterface/1.0")
