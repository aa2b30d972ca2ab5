#pragma once
/// @file PickingInterface.hh
/// A plugin with pick modes (OpenFlipper's PickingInterface). A plugin registers a mode by name
/// with addPickMode(); when the user selects it the viewer switches to picking, every plugin gets
/// slotPickModeChanged(mode), and MouseInterface events arrive with pickMode() == that name.
#include <QCursor>
#include <QToolBar>
#include <QtPlugin>
#include <string>

class PickingInterface {
public:
  virtual ~PickingInterface() {}

private slots:
  /// The active pick mode changed (also when a mode of another plugin was chosen).
  virtual void slotPickModeChanged(const std::string& /*mode*/) {}

signals:
  virtual void addPickMode(const std::string& /*mode*/) {}
  /// A mode that is not listed in the pick-mode menu (set programmatically).
  virtual void addHiddenPickMode(const std::string& /*mode*/) {}
  virtual void setPickModeCursor(const std::string& /*mode*/, QCursor /*cursor*/) {}
  virtual void setPickModeMouseTracking(const std::string& /*mode*/, bool /*mouseTracking*/) {}
  virtual void setPickModeToolbar(const std::string& /*mode*/, QToolBar* /*toolbar*/) {}
  virtual void removePickModeToolbar(const std::string& /*mode*/) {}
};

Q_DECLARE_INTERFACE(PickingInterface, "OpenFlipper.PickingInterface/1.0")
