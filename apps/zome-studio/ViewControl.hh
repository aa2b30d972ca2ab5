#pragma once
// The `viewcontrol` script object (OpenFlipper's Plugin-ViewControl slots), kept in the host:
// it needs the viewer and the object store only, no plugin machinery. Vectors are [x, y, z] arrays
// (or Vector(x, y, z), or {x:, y:, z:} objects): QJSEngine does not convert JS values to QVector3D.
// The View menu calls the same static functions as the slots (one code path).
#include <functional>

#include <QJSValue>
#include <QObject>
#include <QStringList>
#include <QVariantList>

namespace studio {

class ObjectStore;
class ViewerProxy;

class ViewControl : public QObject {
  Q_OBJECT
public:
  ViewControl(std::function<ViewerProxy*()> viewer, ObjectStore* store, QObject* parent = nullptr)
      : QObject(parent), viewer_(std::move(viewer)), store_(store) {}

  /// The standard views, in menu order: front, back, left, right, top, bottom.
  static const QStringList& viewPresetNames();
  /// Shows standard view `name` of the whole scene (GLViewer::setView). False (an error logged)
  /// for an unknown name; false without a message when there is no viewer.
  static bool showViewPreset(ViewerProxy* viewer, const QString& name);
  /// Turns the wireframe of surface `id` (-1: of every surface) on or off and tells the store.
  /// The number of surfaces changed; -1 when `id` is not a surface.
  static int setWireframe(ObjectStore& store, int id, bool on);

public slots:
  /// Fits every visible object into the view.
  void viewAll();
  /// Goes back to the home view.
  void viewHome();
  /// Looks along `direction` with `up` up: two [x, y, z] arrays.
  void setViewingDirection(QJSValue direction, QJSValue up);
  /// One of the standard views of the whole scene: "front", "back", "left", "right", "top" or
  /// "bottom" (the View menu's). False for an unknown name or without a viewer.
  bool setViewPreset(QString name);
  /// The viewer's viewing direction (unit, from the eye into the scene) and screen up, as [x, y, z].
  QVariantList viewingDirection();
  QVariantList upVector();
  /// Draw mode of every surface / of one object: a ";"-separated list of OpenFlipper draw-mode
  /// names, "Wireframe" and "Solid Smooth Shaded" (surfaces are always shaded; "Wireframe" adds the
  /// mesh edges). False for an unknown mode or an object that is not a surface.
  bool setDrawMode(QString mode);
  bool setObjectDrawMode(QString mode, int objectId);
  /// "Solid Smooth Shaded" or "Wireframe;Solid Smooth Shaded"; "" when `objectId` is not a surface.
  QString objectDrawMode(int objectId);

private:
  ViewerProxy* viewer();
  /// Parses a draw-mode list into the wireframe flag; false (an error logged) when it names a mode
  /// the viewer does not draw.
  static bool parseDrawMode(const QString& mode, const char* slot, bool& wireframe);
  std::function<ViewerProxy*()> viewer_;
  ObjectStore* store_;
};

}  // namespace studio
