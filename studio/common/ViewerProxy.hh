#pragma once
/// @file ViewerProxy.hh
/// What plugins may ask of the viewer, without depending on the OpenGL widget: the host installs
/// one (PluginFunctions::setViewerProxy) wrapping its studio::GLViewer; in batch mode without a
/// display there may be none, and PluginFunctions' viewer functions then do nothing.
#include <string>

#include <Eigen/Core>
#include <QImage>
#include <QPoint>

#include "studio/common/Picking.hh"

namespace studio {

class ViewerProxy {
public:
  virtual ~ViewerProxy() = default;
  virtual void updateView() = 0;
  virtual void viewAll() = 0;
  virtual void viewHome() = 0;
  /// Look along `direction` with `up` up (world vectors, need not be unit).
  virtual void setViewingDirection(const Eigen::Vector3d& direction, const Eigen::Vector3d& up) = 0;
  virtual ActionMode actionMode() const = 0;
  virtual void setActionMode(ActionMode mode) = 0;
  virtual std::string pickMode() const = 0;
  virtual void setPickMode(const std::string& mode) = 0;
  /// The element under a widget point.
  virtual PickResult pick(const QPoint& point) = 0;
  /// Renders offscreen at w × h (0 = the widget's size); works while the widget is hidden.
  virtual QImage snapshot(int width, int height) = 0;
  /// How often a live animation (a growth being drawn) should refresh, in ms: as often as the
  /// drawing stays cheap, but at least 10 times a second. 50 unless the viewer knows better.
  virtual int liveRefreshIntervalMs() const { return 50; }
  /// A live animation starts (true) or ends (false): the viewer may draw its frames more cheaply.
  virtual void setLiveAnimation(bool) {}
};

}  // namespace studio
