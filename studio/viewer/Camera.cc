#include "Camera.hh"

#include <algorithm>
#include <cmath>

namespace studio {

void Bounds::add(const QVector3D& p) {
  min = QVector3D(std::min(min.x(), p.x()), std::min(min.y(), p.y()), std::min(min.z(), p.z()));
  max = QVector3D(std::max(max.x(), p.x()), std::max(max.y(), p.y()), std::max(max.z(), p.z()));
}

void Bounds::add(const Bounds& b) {
  if (b.empty()) return;
  add(b.min);
  add(b.max);
}

void Camera::setSceneBounds(const Bounds& b) { scene_ = b; }

void Camera::viewAll(float aspect) {
  if (scene_.empty()) {
    centre_ = QVector3D(0, 0, 0);
    distance_ = 5.f;
    return;
  }
  centre_ = scene_.centre();
  const float r = std::max(scene_.radius(), 1e-4f);
  // The bounding sphere fits the narrower of the two fields of view.
  const float halfY = 0.5f * fovY * 3.14159265f / 180.f;
  const float halfX = std::atan(std::tan(halfY) * (aspect > 0 ? aspect : 1.f));
  distance_ = r / std::sin(std::min(halfX, halfY)) * 1.02f;
}

void Camera::setViewingDirection(const QVector3D& dirIn, const QVector3D& upIn) {
  QVector3D dir = dirIn.normalized();
  if (dir.isNull()) return;
  QVector3D up = upIn - QVector3D::dotProduct(upIn, dir) * dir;
  if (up.length() < 1e-6f) {
    // Pick any perpendicular: world y unless dir is (nearly) along it.
    const QVector3D guess = std::fabs(dir.y()) < 0.9f ? QVector3D(0, 1, 0) : QVector3D(0, 0, 1);
    up = guess - QVector3D::dotProduct(guess, dir) * dir;
  }
  up.normalize();
  const QVector3D right = QVector3D::crossProduct(dir, up);
  // Eye frame: x = right, y = up, z = −dir.
  rotation_ = QQuaternion::fromAxes(right, up, -dir).normalized();
}

void Camera::orbit(float dx, float dy, int height) {
  const float perPixel = 180.f / std::max(height, 1);  // degrees: a full viewport height turns half a circle
  const QQuaternion yaw = QQuaternion::fromAxisAndAngle(up(), -dx * perPixel);
  const QQuaternion pitch = QQuaternion::fromAxisAndAngle(right(), -dy * perPixel);
  rotation_ = (yaw * pitch * rotation_).normalized();
}

void Camera::pan(float dx, float dy, int height) {
  const float half = 0.5f * fovY * 3.14159265f / 180.f;
  const float worldPerPixel = 2.f * distance_ * std::tan(half) / std::max(height, 1);
  centre_ += (-dx * right() + dy * up()) * worldPerPixel;
}

void Camera::zoom(float steps) { setDistance(distance_ * std::pow(0.9f, steps)); }

QVector3D Camera::viewDirection() const { return rotation_.rotatedVector(QVector3D(0, 0, -1)); }
QVector3D Camera::up() const { return rotation_.rotatedVector(QVector3D(0, 1, 0)); }
QVector3D Camera::right() const { return rotation_.rotatedVector(QVector3D(1, 0, 0)); }
QVector3D Camera::eye() const { return centre_ - distance_ * viewDirection(); }

QMatrix4x4 Camera::viewMatrix() const {
  QMatrix4x4 m;
  m.lookAt(eye(), centre_, up());
  return m;
}

QMatrix4x4 Camera::projectionMatrix(float aspect) const {
  const float r = scene_.empty() ? 1.f : std::max(scene_.radius(), 1e-4f);
  // Distance from the eye to the scene centre along the view direction bounds the depth range.
  const float along = QVector3D::dotProduct(scene_.empty() ? centre_ - eye() : scene_.centre() - eye(), viewDirection());
  float farPlane = along + 1.5f * r;
  float nearPlane = along - 1.5f * r;
  farPlane = std::max(farPlane, 1e-3f);
  nearPlane = std::max(nearPlane, farPlane * 1e-3f);
  QMatrix4x4 p;
  p.perspective(fovY, aspect > 0 ? aspect : 1.f, nearPlane, farPlane);
  return p;
}

}  // namespace studio
