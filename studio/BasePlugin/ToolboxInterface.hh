#pragma once
/// @file ToolboxInterface.hh
/// A plugin with a widget in the toolbox dock (OpenFlipper's ToolboxInterface). Emit addToolbox()
/// from pluginsInitialized(); the host owns the widget afterwards. Ctrl+T shows/hides the dock.
#include <QIcon>
#include <QString>
#include <QWidget>
#include <QtPlugin>

class ToolboxInterface {
public:
  virtual ~ToolboxInterface() {}

signals:
  virtual void addToolbox(QString /*name*/, QWidget* /*widget*/) {}
  virtual void addToolbox(QString /*name*/, QWidget* /*widget*/, QIcon* /*icon*/) {}
};

Q_DECLARE_INTERFACE(ToolboxInterface, "OpenFlipper.ToolboxInterface/1.0")
