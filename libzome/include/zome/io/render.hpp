#pragma once
/// @file render.hpp
/// Pictures of a Zome model drawn by libzome itself, as SVG (no display, no GPU): orthographic
/// projection, painter's algorithm (far to near), panels flat-shaded by a fixed light, struts
/// as coloured lines, balls as discs with optional number labels.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "zome/io/palette.hpp"
#include "zome/model.hpp"

namespace zome::io {

/// What a picture contains, in world coordinates.
struct Scene {
  struct Polygon {
    std::vector<Eigen::Vector3d> points;
    Rgb fill;
    double opacity = 1.0;
    bool shade = true;  ///< darken by the angle to the light
  };
  struct Segment {
    Eigen::Vector3d a, b;
    Rgb color;
    double width = 1.0;  ///< pixels
    double opacity = 1.0;
    bool outline = false;  ///< draw a dark border around the line (highlight)
  };
  struct Disc {
    Eigen::Vector3d centre;
    double radius = 2.0;  ///< pixels
    Rgb fill;
    std::string label;    ///< drawn beside the disc when not empty
  };
  std::vector<Polygon> polygons;
  std::vector<Segment> segments;
  std::vector<Disc> discs;
};

/// An orthographic view: world → picture pixels (y down) plus a depth (larger = nearer).
struct View {
  Eigen::Vector3d right{1, 0, 0}, up{0, 1, 0}, toViewer{0, 0, 1};  ///< orthonormal, right-handed
  double pixelsPerUnit = 1.0;
  Eigen::Vector2d centre{0, 0};  ///< world point (in right/up coordinates) at the picture centre
  int width = 800, height = 600;
  /// (x, y) in pixels, z = depth along toViewer.
  Eigen::Vector3d project(const Eigen::Vector3d& p) const;
};

struct RenderOptions {
  int width = 800;    ///< pixels, default 800, range 16..8192
  int height = 600;   ///< pixels, default 600, range 16..8192
  double margin = 0.05;  ///< fraction of the picture left free around the model, default 0.05, range [0, 0.45]
  PanelColoring coloring = PanelColoring::ByShape;  ///< default: triangles vs quads
  bool panels = true;  ///< default true
  bool struts = true;  ///< default true
  bool balls = true;   ///< default true
  /// @throws zome::OptionsError naming the field that is out of range.
  void validate() const;
};

/// The orientation used for every picture of `model`: looking along the mean panel normal
/// (area weighted, world frame), tilted a little so that relief shows, world +Y up when possible.
View modelOrientation(const ZomeModel& model);
/// `orientation` scaled and centred so that `points` fill a width × height picture with the margin.
View fitView(View orientation, const std::vector<Eigen::Vector3d>& points, int width, int height, double margin);

/// The whole model as a scene (panels shaded by colouring, struts in Zometool colours, balls).
/// Sizes of lines and discs are chosen for `view` (b0 on screen).
Scene modelScene(const ZomeModel& model, const RenderOptions& options, const View& view);

/// Draws a scene: an <svg> element (standalone document when `xmlHeader`). Primitives entirely
/// outside the picture are skipped.
std::string renderSvg(const Scene& scene, const View& view, bool xmlHeader = false);

/// Text escaped for XML/HTML content and attribute values (< > & ").
std::string escapeXml(const std::string& s);

/// The model, fitted to the picture, as an SVG document.
/// @throws zome::OptionsError (options), zome::InputError (model not exportable).
std::string renderModelSvg(const ZomeModel& model, const RenderOptions& options = {});

}  // namespace zome::io
