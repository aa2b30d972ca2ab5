#pragma once
/// @file bom.hpp
/// The parts of a Zome model and its parts list (bill of materials): balls, struts per colour
/// and length with Zometool part names (B0..R2) and the part codes of vZome's own parts list
/// (PZB-BAL-W, PST-B0-BLU, ...), panels per class of P (T01..T29, Q001..Q118), totals and the
/// real dimensions. Written as CSV or JSON (docs/export.md lists the columns and keys).
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "zome/io/physical.hpp"
#include "zome/lattice.hpp"
#include "zome/model.hpp"

namespace zome::io {

/// One strut of a model: an undirected panel edge, stored from the lower to the higher node index.
struct ModelStrut {
  int from = -1;  ///< node index (from < to)
  int to = -1;    ///< node index
  Strut strut;    ///< the Zome strut with vector nodes[to] − nodes[from]
};

/// Every strut of the model (the distinct panel edges), in order of first appearance while
/// walking the panels in order and each panel's edges in order.
/// @throws zome::InputError if an edge is not a Zome strut or an index is out of range.
std::vector<ModelStrut> modelStruts(const ZomeModel& model);

/// The refusal every writer applies before writing anything: the model must be non-empty and
/// pass the validator (checkModel, zome/check.hpp) with no violation.
/// @throws zome::InputError naming the number of violations and the first one.
void requireExportable(const ZomeModel& model);

/// Part code of a ball in vZome's parts list: "PZB-BAL-W" (white ball).
std::string ballPartCode();
/// A strut kind for people: "blue short", "yellow medium", "red long".
std::string strutKindDescription(StrutKind kind);
/// Part code of a strut kind in vZome's parts list: "PST-B0-BLU", "PST-Y2-YEL", "PST-R1-RED".
std::string strutPartCode(StrutKind kind);

/// How many panels of one class the model has.
struct PanelCount {
  int panelClass = -1;     ///< index into PanelTable::classes()
  std::string name;        ///< "T07", "Q031", ...
  int corners = 0;         ///< 3 or 4
  std::string edges;       ///< canonical edge sequence, e.g. "B0 B0 Y1"
  int count = 0;
};

/// The parts list of a model.
struct PartsList {
  int balls = 0;                                 ///< one per node
  std::array<int, kNumStrutKinds> struts{};      ///< per StrutKind::index() (B0 B1 B2 Y0 Y1 Y2 R0 R1 R2)
  int strutTotal = 0;
  int triangles = 0, quads = 0;
  std::vector<PanelCount> panels;                ///< classes with count > 0, in class order
  PhysicalSize size;                             ///< real dimensions (ball centres)
  int panelTotal() const { return triangles + quads; }
};

/// Counts the parts of a valid model (calls requireExportable first).
PartsList partsList(const ZomeModel& model);

/// CSV text: header `section,part,code,description,count,length_mm`, one row per ball type,
/// strut kind (all nine), panel class present, total and dimension.
std::string partsListCsv(const PartsList& parts);
/// JSON document {"format":"zome-parts","version":1,"balls":..,"struts":[..],"panels":[..],
/// "totals":{..},"dimensions_mm":{..}}.
nlohmann::json partsListJson(const PartsList& parts);

/// The JSON document as the files hold it (2-space indent, final newline).
std::string partsListJsonText(const PartsList& parts);

/// Writes the parts list of `model` atomically: JSON if `path` ends in ".json", CSV otherwise.
/// @throws zome::InputError if the model is not exportable, zome::Error if the file cannot be written.
void writePartsList(const ZomeModel& model, const std::string& path);
/// Writes the CSV form regardless of the extension.
void writePartsListCsv(const ZomeModel& model, const std::string& path);
/// Writes the JSON form regardless of the extension.
void writePartsListJson(const ZomeModel& model, const std::string& path);

}  // namespace zome::io
