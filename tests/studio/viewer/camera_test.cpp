// Camera math (no GL).
#include <cmath>

#include <gtest/gtest.h>

#include "studio/viewer/Camera.hh"

TEST(ViewerCamera, ViewingDirectionGivesAnOrthonormalFrame) {
  studio::Camera c;
  c.setViewingDirection(QVector3D(1, -2, 0.5f), QVector3D(0, 1, 0));
  const QVector3D d = QVector3D(1, -2, 0.5f).normalized();
  EXPECT_NEAR((c.viewDirection() - d).length(), 0, 1e-5);
  EXPECT_NEAR(QVector3D::dotProduct(c.up(), c.viewDirection()), 0, 1e-5);
  EXPECT_NEAR(QVector3D::dotProduct(c.right(), c.up()), 0, 1e-5);
  EXPECT_NEAR(c.up().length(), 1, 1e-5);
  EXPECT_GT(c.up().y(), 0);
  // An up parallel to the direction is replaced, not a NaN.
  c.setViewingDirection(QVector3D(0, 1, 0), QVector3D(0, 1, 0));
  EXPECT_NEAR(QVector3D::dotProduct(c.up(), c.viewDirection()), 0, 1e-5);
  EXPECT_FALSE(std::isnan(c.up().x()));
}

TEST(ViewerCamera, ViewAllFitsTheBoundsInTheFrustum) {
  studio::Camera c;
  studio::Bounds b;
  b.add(QVector3D(-3, -1, -2));
  b.add(QVector3D(5, 2, 1));
  c.setSceneBounds(b);
  c.setViewingDirection(QVector3D(0.2f, -0.3f, -1), QVector3D(0, 1, 0));
  c.viewAll();
  EXPECT_NEAR((c.centre() - b.centre()).length(), 0, 1e-5);
  const QMatrix4x4 pv = c.projectionMatrix(4.f / 3) * c.viewMatrix();
  for (int i = 0; i < 8; ++i) {
    const QVector3D corner(i & 1 ? b.max.x() : b.min.x(), i & 2 ? b.max.y() : b.min.y(), i & 4 ? b.max.z() : b.min.z());
    const QVector4D p = pv * QVector4D(corner, 1);
    for (float v : {p.x() / p.w(), p.y() / p.w(), p.z() / p.w()}) {
      EXPECT_GT(v, -1.f);
      EXPECT_LT(v, 1.f);
    }
  }
}

TEST(ViewerCamera, OrbitKeepsCentreAndDistancePanMovesCentreZoomScalesDistance) {
  studio::Camera c;
  c.setCentre(QVector3D(1, 2, 3));
  c.setDistance(10);
  c.orbit(40, -25, 300);
  EXPECT_NEAR((c.eye() - c.centre()).length(), 10, 1e-4);
  EXPECT_NEAR((c.centre() - QVector3D(1, 2, 3)).length(), 0, 1e-6);
  const QVector3D before = c.centre();
  c.pan(30, 0, 300);
  EXPECT_NEAR(QVector3D::dotProduct(c.centre() - before, c.viewDirection()), 0, 1e-5);
  EXPECT_GT((c.centre() - before).length(), 0.1f);
  c.zoom(1);
  EXPECT_NEAR(c.distance(), 9, 1e-4);
}
