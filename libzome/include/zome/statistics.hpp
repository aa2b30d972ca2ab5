#pragma once
/// @file statistics.hpp
/// Counts that describe a Zome model: panels by kind, struts by colour and length, and the
/// figures of the paper's Table 1 (quad:tri ratio, share of red/blue/yellow struts). The engine's
/// report and `zome check` print the same figures from here.
#include <array>
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "zome/lattice.hpp"
#include "zome/model.hpp"

namespace zome {

struct ModelStatistics {
  size_t nodes = 0;      ///< entries of ZomeModel::nodes
  size_t faces = 0;      ///< panels (of any size)
  size_t triangles = 0;  ///< panels with 3 corners
  size_t quads = 0;      ///< panels with 4 corners
  size_t struts = 0;     ///< unique undirected panel edges that are Zome struts
  size_t nonStrutEdges = 0;  ///< unique undirected panel edges that are not struts (a violation)
  double quadTriRatio = 0;   ///< quads / triangles; +inf if there are quads and no triangles, 0 if neither
  std::array<size_t, kNumStrutKinds> strutsByKind{};  ///< indexed by StrutKind::index() (B0..B2, Y0..Y2, R0..R2)
  double percentRed = 0, percentBlue = 0, percentYellow = 0;  ///< shares of `struts`, in percent

  /// {"nodes", "faces", "triangles", "quads", "struts", "non_strut_edges", "quad_tri_ratio" (null if
  /// infinite), "struts_by_kind": {"B0": n, ...}, "percent_red", "percent_blue", "percent_yellow"}.
  nlohmann::json toJson() const;
  /// A few human-readable lines (no trailing newline), e.g.
  /// "faces 512 (triangles 180, quads 332), quad:tri 1.84" / "struts 1061: B0 300 ..." / "%r/%b/%y ...".
  std::string toText() const;
};

/// Counts of `model`. Panel corners that are not valid node indices are skipped (the validator
/// reports them), so this never throws on a malformed model.
ModelStatistics computeStatistics(const ZomeModel& model);

}  // namespace zome
