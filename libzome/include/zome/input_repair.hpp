#pragma once
/// @file input_repair.hpp
/// Turning what users bring (scans with holes, closed models, broken files) into the disk that
/// growing needs, by obvious, documented steps that the report names: weld identical vertices,
/// drop degenerate and duplicate faces, split non-manifold vertices and edges, make the
/// orientation consistent, keep one component, open a closed surface with a cut, fill the holes
/// inside the rim. What cannot be repaired is refused with one line naming the problem and where
/// it is. docs/robustness.md lists every case and the answer.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "zome/inspect.hpp"
#include "zome/mesh_io.hpp"
#include "zome/trimesh.hpp"

namespace zome {

/// How a closed (or any) surface is opened into a disk before growing.
struct CutOptions {
  enum class Mode {
    None,    ///< no cut: a closed surface is refused with a message that suggests one
    Auto,    ///< the lowest plane cut of the bottom (then the back, ...) that leaves a disk
    Plane,   ///< remove the part behind `planePoint`, `planeNormal` (keep the side the normal points to)
    Vertex,  ///< keep the geodesic disk around file vertex `vertex`
  };
  Mode mode = Mode::None;
  Eigen::Vector3d planePoint = Eigen::Vector3d::Zero();
  Eigen::Vector3d planeNormal = Eigen::Vector3d::UnitY();
  long vertex = -1;
  /// Vertex mode: the geodesic radius is the smallest that keeps this share of the area. Default 0.9.
  double keepAreaShare = 0.9;
};

struct PrepareOptions {
  CutOptions cut;
  /// Which connected component to keep when there are several: -1 the largest by area (default),
  /// K >= 0 the K-th by decreasing area (0 = the largest).
  long component = -1;
  /// Fill every boundary loop but the rim (the longest loop) so that growing sees a disk. Default
  /// true; false refuses a surface with holes.
  bool fillHoles = true;
  /// Refuse every defect instead of repairing it (the behaviour before repairs existed). Default false.
  bool strict = false;
};

/// One hole (a boundary loop other than the rim) that was filled for growing.
struct FilledHole {
  int edges = 0;          ///< boundary edges of the loop
  double perimeter = 0;   ///< world length of the loop
  double area = 0;        ///< area of the patch that fills it
  int patchFaces = 0;     ///< triangles of the patch
  bool faired = true;     ///< CGAL fairing succeeded (else the patch is refined but not faired)
  bool beforeCut = false; ///< filled to close the surface before a cut (the cut may remove it again)
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< centroid of the loop's vertices
  /// Face indices of the patch in PreparedSurface::mesh (empty for a hole filled before a cut:
  /// the cut renumbers the faces). openLargeHoles (open_holes.hpp) reads them.
  std::vector<int> patch;
};

/// The disk to grow on and what was done to get it.
struct PreparedSurface {
  TriMesh mesh;                    ///< a usable disk (MeshReport::isDisk() of its triangles)
  MeshReport input;                ///< the report of the raw input
  std::vector<std::string> steps;  ///< one line per repair, in the order done; empty: used as it is
  std::vector<FilledHole> holes;   ///< the holes filled for growing
  double removedArea = 0;          ///< area cut away or dropped with other components
  /// True when `mesh` is the input as read (vertex i is vertex i of the file).
  bool unchanged() const { return steps.empty(); }
  /// {"steps": [...], "holes": [...], "removed_area": ...}
  nlohmann::json toJson() const;
};

/// Repairs and opens `soup` into a disk as described above.
/// @throws InputError "<file>: <problem>" naming the defect and where it is, when no documented
///   step repairs it (a used vertex with a NaN/inf coordinate, a closed surface without a cut, a
///   cut that leaves no disk, a surface with handles, holes with fillHoles false, ...).
/// @throws OptionsError for a cut vertex or component index out of range or a zero plane normal.
PreparedSurface prepareSurface(const PolygonSoup& soup, const PrepareOptions& options = {});

}  // namespace zome
