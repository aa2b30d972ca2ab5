#pragma once
/// @file MouseInterface.hh
/// Mouse events of the viewer (OpenFlipper's MouseInterface). Every plugin receives every event;
/// a plugin reacts only when PluginFunctions::actionMode() == studio::ActionMode::Picking and
/// PluginFunctions::pickMode() is one of its own modes.
#include <QMouseEvent>
#include <QWheelEvent>
#include <QtPlugin>
#include <string>

class MouseInterface {
public:
  virtual ~MouseInterface() {}

private slots:
  /// A wheel event; `mode` is the current pick mode.
  virtual void slotMouseWheelEvent(QWheelEvent* /*event*/, const std::string& /*mode*/) {}
  /// A press, move, release or double click in picking mode.
  virtual void slotMouseEvent(QMouseEvent* /*event*/) {}
};

Q_DECLARE_INTERFACE(MouseInterface, "OpenFlipper.MouseInterface/1.0")
