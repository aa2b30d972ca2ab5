#pragma once
/// @file exporters.hpp
/// The one table of Zome model export formats. `zome export` (one flag per format, --<key>) and
/// Zome Studio's export plugin (one save filter per format) both read it, so the formats, their
/// extensions, descriptions and writers cannot drift apart between the two.
#include <functional>
#include <string>
#include <vector>

#include "zome/io/bom.hpp"
#include "zome/io/build_sheet.hpp"
#include "zome/io/mesh_export.hpp"
#include "zome/io/struts_export.hpp"
#include "zome/model.hpp"

namespace zome::io {

/// Options of every writer in the table (each format reads the part it needs).
struct ExportOptions {
  MeshExportOptions mesh;    ///< obj, ply, off (zome export --color-by)
  StrutSolidOptions solid;   ///< struts-obj (--solid-units)
  BuildSheetOptions sheet;   ///< build-sheet (--steps, --title)
  /// @throws zome::OptionsError naming the field (see each struct's validate()).
  void validate() const;
};

struct ExportFormat {
  std::string key;                      ///< "vzome", "obj", ...; the CLI flag is --<key>
  std::vector<std::string> extensions;  ///< lower case with the dot, preferred first (".vzome")
  std::string valueName;                ///< the flag's value in `zome export --help` ("F.vZome")
  std::string description;              ///< one line for help texts
  std::string filterName;               ///< short name for a file dialog filter ("vZome")
  /// Writes the model (atomically, after requireExportable) to `path`.
  std::function<void(const ZomeModel&, const std::string& path, const ExportOptions&)> write;
  /// Files written beside `path` (the .mtl of OBJ outputs); empty for single-file formats.
  std::function<std::vector<std::string>(const std::string& path)> companions;
  /// What `zome export` prints in parentheses after "wrote <files>" ("panel mesh", ...).
  std::function<std::string(const PartsList&, const ExportOptions&)> summary;
};

/// Every format, in the order `zome export` writes them: vzome, obj, ply, off, struts-obj, bom,
/// bom-json, build-sheet, svg.
const std::vector<ExportFormat>& exportFormats();

/// The format with this key, nullptr if none.
const ExportFormat* findExportFormat(const std::string& key);

/// The format a file name asks for, by its extension (case-insensitive); the longest matching
/// extension wins, then table order (".obj" is the panel mesh, ".struts.obj" the balls and struts
/// as solids, ".json" the JSON parts list). A name ending in
/// ".zome.json" (the native model format, written by io::writeModel) and an unknown extension
/// give nullptr.
const ExportFormat* exportFormatForPath(const std::string& path);

/// The line `zome export` prints for a written file: "wrote F (vZome: 10 balls, 17 struts, 6 panels)".
std::string writtenMessage(const ExportFormat& format, const std::string& path, const PartsList& parts,
                           const ExportOptions& options);

}  // namespace zome::io
