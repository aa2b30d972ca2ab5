#pragma once
// The `viewcontrol` script object (OpenFlipper's Plugin-ViewControl slots), kept in the host:
// it needs the viewer only, no plugin machinery. Vectors are [x, y, z] arrays (or Vector(x, y, z),
// or {x:, y:, z:} objects): QJSEngine does not convert JS values to QVector3D.
#include <functional>

#include <QJSValue>
#include <QObject>

namespace studio {

class ViewerProxy;

class ViewControl : public QObject {
  Q_OBJECT
public:
  explicit ViewControl(std::function<ViewerProxy*()> viewer, QObject* parent = nullptr)
      : QObject(parent), viewer_(std::move(viewer)) {}

public slots:
  /// Fits every visible object into the view.
  void viewAll();
  /// Goes back to the home view.
  void viewHome();
  /// Looks along `direction` with `up` up: two [x, y, z] arrays.
  void setViewingDirection(QJSValue direction, QJSValue up);

private:
  ViewerProxy* viewer();
  std::function<ViewerProxy*()> viewer_;
};

}  // namespace studio
