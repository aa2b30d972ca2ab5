#pragma once
// The `viewcontrol` script object (OpenFlipper's Plugin-ViewControl slots), kept in the host:
// it needs the viewer only, no plugin machinery. Vectors are [x, y, z] arrays
// (or Vector(x, y, z), or {x:, y:, z:} objects): QJSEngine does not convert JS values to QVector3D.
// The View menu calls the same static functions as the slots (one code path).
#include <functional>

#include <QJSValue>
#include <QObject>
#include <QStringList>
#include <QVariantList>

namespace studio {

class ViewerProxy;

class ViewControl : public QObject {
  Q_OBJECT
public:
  explicit ViewControl(std::function<ViewerProxy*()> viewer, QObject* parent = nullptr)
      : QObject(parent), viewer_(std::move(viewer)) {}

  /// The standard views, in menu order: front, back, left, right, top, bottom.
  static const QStringList& viewPresetNames();
  /// Shows standard view `name` of the whole scene (GLViewer::setView). False (an error logged)
  /// for an unknown name; false without a message when there is no viewer.
  static bool showViewPreset(ViewerProxy* viewer, const QString& name);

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

private:
  ViewerProxy* viewer();
  std::function<ViewerProxy*()> viewer_;
};

}  // namespace studio
