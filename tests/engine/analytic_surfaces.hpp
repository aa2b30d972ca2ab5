#pragma once
// Analytic SurfaceQuery implementations for testing the engine without a mesh.
#include <cmath>

#include "zome/surface_query.hpp"

namespace zome::test {

/// The disk r <= R in the plane z = 0, normal +z, G = r / R.
class PlaneDisk : public SurfaceQuery {
public:
  explicit PlaneDisk(double radius) : R_(radius) {}
  SurfacePoint project(const Eigen::Vector3d& x) const override {
    SurfacePoint s;
    Eigen::Vector2d q(x.x(), x.y());
    const double r = q.norm();
    if (r > R_) {
      q *= R_ / r;
      s.onBoundary = true;
    }
    s.point = Eigen::Vector3d(q.x(), q.y(), 0);
    s.normal = Eigen::Vector3d::UnitZ();
    s.field = std::min(1.0, q.norm() / R_);
    s.rimDistance = R_ - q.norm();
    s.distance = (x - s.point).norm();
    return s;
  }
  double area() const { return M_PI * R_ * R_; }

private:
  double R_;
};

/// The disk r <= R in the plane z = 0 without the slot |x − x0| < w/2 (a hole of S: points over
/// it project onto its nearer edge, on ∂S), normal +z, G = r / R. A panel may bridge the slot with
/// its cost samples on both sides: the test surface of the finer distance grid.
class SlottedPlane : public SurfaceQuery {
public:
  SlottedPlane(double radius, double x0, double width) : disk_(radius), R_(radius), x0_(x0), w_(width) {}
  SurfacePoint project(const Eigen::Vector3d& x) const override {
    SurfacePoint s = disk_.project(x);
    const double off = s.point.x() - x0_;
    if (std::abs(off) < w_ / 2) {
      s.point.x() = x0_ + (off < 0 ? -w_ / 2 : w_ / 2);
      s.onBoundary = true;
      s.field = std::min(1.0, s.point.norm() / R_);
      s.distance = (x - s.point).norm();
    }
    s.rimDistance = std::min(s.rimDistance, std::abs(s.point.x() - x0_) - w_ / 2);
    return s;
  }

private:
  PlaneDisk disk_;
  double R_, x0_, w_;
};

/// A spherical cap of the sphere with radius Rs centred at (0, 0, −Rs) (top at the origin),
/// polar angles up to thetaMax; outward normals; G = θ / θmax.
class SphericalCap : public SurfaceQuery {
public:
  SphericalCap(double sphereRadius, double thetaMax) : Rs_(sphereRadius), tmax_(thetaMax) {}
  SurfacePoint project(const Eigen::Vector3d& x) const override {
    SurfacePoint s;
    const Eigen::Vector3d c(0, 0, -Rs_);
    Eigen::Vector3d d = x - c;
    if (d.norm() < 1e-12) d = Eigen::Vector3d::UnitZ();
    d.normalize();
    double theta = std::acos(std::max(-1.0, std::min(1.0, d.z())));
    if (theta > tmax_) {
      const double phi = std::atan2(d.y(), d.x());
      theta = tmax_;
      d = Eigen::Vector3d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      s.onBoundary = true;
    }
    s.point = c + Rs_ * d;
    s.normal = d;
    s.field = theta / tmax_;
    s.rimDistance = Rs_ * (tmax_ - theta);
    s.distance = (x - s.point).norm();
    return s;
  }
  double area() const { return 2 * M_PI * Rs_ * Rs_ * (1 - std::cos(tmax_)); }

private:
  double Rs_, tmax_;
};

}  // namespace zome::test
