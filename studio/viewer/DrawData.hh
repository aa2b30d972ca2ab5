#pragma once
/// @file DrawData.hh
/// What the viewer uploads to the GPU, as flat arrays (no GL here): a surface as indexed
/// triangles in the ORIGINAL vertex order, a Zome model as ball and strut instances plus panel
/// triangles, overlays as points, lines and triangles. Built from the objects by the functions
/// below; every piece of Zome geometry (which struts a model has, the ball's shape, the colours)
/// comes from libzome.
#include <array>
#include <cstdint>
#include <vector>

#include <map>
#include <string>

#include "Camera.hh"
#include "studio/common/Overlay.hh"
#include "zome/model.hpp"
#include "zome/trimesh.hpp"

namespace studio {
class BaseObject;
}

namespace studio::draw {

using Rgba = std::array<float, 4>;

struct SurfaceData {
  std::vector<float> positions;   ///< 3 per vertex, vertex i of the mesh at i
  std::vector<float> normals;     ///< 3 per vertex (OpenMesh's vertex normal)
  std::vector<float> colors;      ///< 4 per vertex; empty = the default surface colour
  std::vector<uint32_t> triangles;  ///< 3 vertex indices per triangle
  std::vector<int> faceOfTriangle;  ///< mesh face index of each triangle (the pick reports it)
  std::vector<uint32_t> edges;      ///< 2 vertex indices per mesh edge (wireframe)
  bool wireframe = false;
};

/// One instance of the ball or strut mesh: a column-major model matrix and a colour.
struct Instance {
  std::array<float, 16> matrix;
  Rgba color;
};

struct ModelData {
  std::vector<Instance> balls;   ///< instance i = node i
  std::vector<Instance> struts;  ///< instance i = zome::io::modelStruts(model)[i]
  /// Panel triangles (fans of each panel), per vertex: position 3, normal 3, colour 4.
  std::vector<float> panelVertices;
  std::vector<uint32_t> panelOfVertex;  ///< panel index of each panel vertex
};

/// Overlay primitives in world coordinates.
struct OverlayData {
  std::vector<float> points;     ///< 8 per point: x y z r g b a size(pixels)
  /// Segments as screen-aligned quads (core profiles have no wide lines), 6 vertices per segment,
  /// 13 floats per vertex: from xyz, to xyz, rgba, width(pixels), end (0 from, 1 to), side (±1).
  std::vector<float> lines;
  std::vector<float> triangles;  ///< 7 per vertex (xyz rgba), 3 vertices per triangle
  bool empty() const { return points.empty() && lines.empty() && triangles.empty(); }
};

/// Everything drawn for one object.
struct ObjectData {
  int id = 0;
  uint64_t generation = 0;  ///< changes whenever the arrays change (the GPU copy is refreshed)
  enum class Kind { Surface, Model, Other } kind = Kind::Other;
  SurfaceData surface;
  ModelData model;
  OverlayData overlay;
  Bounds bounds;
};

/// Default surface colour (a light sage green, apart from every Zome colour).
Rgba defaultSurfaceColor();
/// Colour of panels that have no highlight: zome::io::panelColor by shape, translucent.
float panelAlpha();

/// Surface arrays of `mesh` (deleted faces skipped; vertex indices kept as in the mesh).
/// `vertexColors`: empty, or one RGBA per vertex (otherwise ignored).
SurfaceData surfaceData(const zome::TriMesh& mesh, const std::vector<studio::Rgba>& vertexColors, bool wireframe);
/// Model arrays: balls at the nodes, struts from zome::io::modelStruts as cylinders with the
/// real strut lengths and about the real thickness, panels translucent. `panelHighlight`
/// (panel index → colour) replaces those panels' colours.
/// @throws StrutsMissing (with everything but the struts) if a panel edge is not a Zome strut.
ModelData modelData(const zome::ZomeModel& model, const std::map<int, studio::Rgba>& panelHighlight);
/// What modelData throws when a panel edge is not a Zome strut: the balls and panels, and why.
struct StrutsMissing {
  ModelData data;
  std::string reason;
};
/// Appends the primitives of `overlay` to `out` (nothing if it is hidden).
void appendOverlay(const Overlay& overlay, OverlayData& out);

/// The shared meshes the instances are drawn with: position 3 + normal 3 per vertex, triangles.
struct Mesh {
  std::vector<float> vertices;
  std::vector<uint32_t> indices;
};
/// The Zometool ball (zome::io::ballPolyhedron, lattice units, flat faces).
Mesh ballMesh();
/// The ball far away (a few pixels on screen): an icosahedron with its corners on the 12 red
/// (five-fold) slot axes and its faces normal to the 20 yellow ones, radius 1.2 lattice units.
Mesh coarseBallMesh();
/// A unit cylinder along +z from z = 0 to 1 with radius 1 (no caps: the balls hide the ends).
Mesh cylinderMesh(int sides);
/// Appends `b` to `a` (indices shifted); returns the index offset where b's indices start.
size_t appendMesh(Mesh& a, const Mesh& b);

/// Bounds of the arrays (balls with their size).
Bounds boundsOf(const ObjectData& data);

/// Everything drawn for `object` (a SurfaceObject or ZomeModelObject; its visible overlays),
/// with bounds; `generation` is stored for the GPU cache. A model whose struts are not Zome
/// struts is drawn as balls and panels only (the error goes to `warning` when not null).
ObjectData objectData(const BaseObject& object, uint64_t generation, std::string* warning = nullptr);

}  // namespace studio::draw
