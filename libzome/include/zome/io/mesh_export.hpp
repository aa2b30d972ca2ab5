#pragma once
/// @file mesh_export.hpp
/// The panel mesh of a Zome model as OBJ (+ MTL), PLY or OFF, one vertex per node and one
/// polygon per panel (counter-clockwise seen from the normal side), with per-panel colours.
#include <string>

#include "zome/io/palette.hpp"
#include "zome/model.hpp"

namespace zome::io {

struct MeshExportOptions {
  PanelColoring coloring = PanelColoring::ByClass;  ///< default: one colour per panel class
  bool world = true;       ///< default true: world coordinates (transform applied); false: lattice coordinates
  int precision = 10;      ///< significant digits of coordinates, default 10, range 3..17
  /// @throws zome::OptionsError naming the field if precision is outside 3..17.
  void validate() const;
};

/// OBJ text; faces grouped by material (`usemtl T07` per class, or `triangle`/`quad`), with
/// `mtllib <mtlName>` when mtlName is not empty.
std::string objText(const ZomeModel& model, const MeshExportOptions& options, const std::string& mtlName);
/// MTL text defining every material objText uses (Kd = the panel colour).
std::string mtlText(const ZomeModel& model, const MeshExportOptions& options);
/// ASCII PLY: vertex x y z (double), face vertex_indices + red green blue (uchar).
std::string plyText(const ZomeModel& model, const MeshExportOptions& options);
/// OFF with a colour after each face's indices ("4 a b c d r g b", integers 0..255).
std::string offText(const ZomeModel& model, const MeshExportOptions& options);

/// Writes F.obj and, beside it, F.mtl (same name, extension replaced), both atomically.
/// Every writer refuses an invalid model (requireExportable) before writing anything.
/// @throws zome::InputError (invalid model), zome::OptionsError, zome::Error (file system).
void writeObj(const ZomeModel& model, const std::string& path, const MeshExportOptions& options = {});
void writePly(const ZomeModel& model, const std::string& path, const MeshExportOptions& options = {});
void writeOff(const ZomeModel& model, const std::string& path, const MeshExportOptions& options = {});

/// The MTL path that writeObj writes beside `objPath` ("out/m.obj" → "out/m.mtl").
std::string mtlPathFor(const std::string& objPath);

}  // namespace zome::io
