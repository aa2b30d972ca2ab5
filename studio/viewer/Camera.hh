#pragma once
/// @file Camera.hh
/// The viewer's camera: a perspective eye orbiting a centre point (OpenFlipper's examiner
/// behaviour). Pure math on Qt's vector types, no GL, so it is tested without a context.
#include <QMatrix4x4>
#include <QQuaternion>
#include <QVector3D>

namespace studio {

/// An axis-aligned box in world coordinates; empty until something is added.
struct Bounds {
  QVector3D min{1e30f, 1e30f, 1e30f}, max{-1e30f, -1e30f, -1e30f};
  bool empty() const { return min.x() > max.x(); }
  void add(const QVector3D& p);
  void add(const Bounds& b);
  QVector3D centre() const { return (min + max) * 0.5f; }
  float radius() const { return empty() ? 0.f : (max - min).length() * 0.5f; }
};

class Camera {
public:
  /// Vertical field of view in degrees (default 30).
  float fovY = 30.f;

  /// Sets the scene size the clipping planes are fitted to (centre and radius of everything drawn).
  void setSceneBounds(const Bounds& b);
  /// Looks at the whole scene from the current direction, in a viewport of aspect width/height.
  void viewAll(float aspect = 1.f);
  /// Looks along `dir` (from the eye towards the scene) with `up` pointing up on the screen; keeps the
  /// centre and distance. A zero or parallel up is replaced by a perpendicular one.
  void setViewingDirection(const QVector3D& dir, const QVector3D& up);
  /// Rotates about the centre for a mouse move of (dx, dy) pixels in a viewport `height` pixels high
  /// (a trackball: horizontal motion about the screen's up, vertical about its right).
  void orbit(float dx, float dy, int height);
  /// Moves centre and eye in the view plane so the point under the cursor follows it.
  void pan(float dx, float dy, int height);
  /// Moves towards (steps > 0) or away from the centre by 10 % per step.
  void zoom(float steps);

  QVector3D centre() const { return centre_; }
  float distance() const { return distance_; }
  QVector3D eye() const;
  QVector3D viewDirection() const;  ///< unit, from the eye into the scene
  QVector3D up() const;             ///< unit, screen up in world coordinates
  QVector3D right() const;          ///< unit, screen right in world coordinates

  QMatrix4x4 viewMatrix() const;
  /// Perspective projection for a viewport of aspect width/height, near/far fitted to the scene.
  QMatrix4x4 projectionMatrix(float aspect) const;

  void setCentre(const QVector3D& c) { centre_ = c; }
  void setDistance(float d) { distance_ = d > 1e-6f ? d : 1e-6f; }
  QQuaternion orientation() const { return rotation_; }
  void setOrientation(const QQuaternion& q) { rotation_ = q.normalized(); }

private:
  QVector3D centre_{0, 0, 0};
  float distance_ = 5.f;
  QQuaternion rotation_;  ///< eye frame → world (identity: looking along −z, y up)
  Bounds scene_;
};

}  // namespace studio
