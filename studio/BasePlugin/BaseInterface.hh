#pragma once
/// @file BaseInterface.hh
/// The interface every Zome Studio plugin implements (OpenFlipper's BaseInterface).
///
/// As in OpenFlipper, the interface classes are not QObjects: the "signals" below are empty virtual
/// functions that a plugin re-declares in its own `signals:` section (moc then implements them),
/// and the "slots" are re-declared in the plugin's `slots:` sections. The host connects by name
/// (SIGNAL()/SLOT() strings) only where the plugin's meta-object has the method.
///
/// Batch mode (-b) loads only plugins whose meta-object has a `noguiSupported()` slot: declare
/// `void noguiSupported() {}` under `public slots:` in the plugin class (it is not declared here,
/// because a slot declared in a non-QObject interface is invisible to the host's QMetaObject check).
#include <QString>
#include <QStringList>
#include <QtPlugin>

class BaseInterface {
signals:
  /// Ask the host to redraw the viewer.
  virtual void updateView() {}
  /// The object with this id changed (geometry, colours or overlays); the host re-draws it and
  /// calls slotObjectUpdated(id) on every plugin.
  virtual void updatedObject(int /*objectId*/) {}
  /// Describe a scriptable slot for help("plugin"): slot signature name, description, parameter
  /// names and parameter descriptions (same lengths).
  virtual void setSlotDescription(QString /*slotName*/, QString /*slotDescription*/, QStringList /*parameters*/,
                                  QStringList /*descriptions*/) {}

public:
  virtual ~BaseInterface() {}
  /// Name of the plugin; the script object is name().remove(" ").toLower().
  virtual QString name() = 0;
  /// One line shown in the plugin list.
  virtual QString description() = 0;

private slots:
  /// Called once after loading, before any other plugin's pluginsInitialized() (no GUI yet).
  virtual void initializePlugin() {}
  /// Called once after every plugin is initialised: build toolboxes and describe slots here.
  virtual void pluginsInitialized() {}
  /// An object changed (emitted by any plugin or the host).
  virtual void slotObjectUpdated(int /*objectId*/) {}
  /// Every object was deleted.
  virtual void slotAllCleared() {}
  /// The view (camera) changed.
  virtual void slotViewChanged() {}

public slots:
  virtual QString version() { return QString("-1"); }
};

Q_DECLARE_INTERFACE(BaseInterface, "OpenFlipper.BaseInterface/1.0")
