#pragma once
/// @file Overlay.hh
/// Plugin-owned primitives drawn over an object: points with a size, line segments, filled
/// translucent polygons (front, chosen segment, ghost candidates, seed marker, symmetry plane).
/// World coordinates; colours RGBA in [0, 1]. The viewer draws them without knowing their meaning.
#include <vector>

#include <Eigen/Core>

namespace studio {

struct Rgba {
  float r = 1, g = 1, b = 1, a = 1;
};

struct Overlay {
  struct Point {
    Eigen::Vector3d position;
    float size = 6;  ///< screen pixels
    Rgba color;
  };
  struct Segment {
    Eigen::Vector3d from, to;
    float width = 2;  ///< screen pixels
    Rgba color;
  };
  struct Polygon {
    std::vector<Eigen::Vector3d> corners;  ///< a planar convex polygon (triangles, quads, …)
    Rgba color;                            ///< usually translucent (a < 1)
  };
  std::vector<Point> points;
  std::vector<Segment> segments;
  std::vector<Polygon> polygons;
  bool visible = true;

  void clear() {
    points.clear();
    segments.clear();
    polygons.clear();
  }
  bool empty() const { return points.empty() && segments.empty() && polygons.empty(); }
};

}  // namespace studio
