#pragma once
/// @file check.hpp
/// The validator: exact checks that a ZomeModel can be built from real Zometool parts and is a
/// proper disk-topology panel mesh. This is what `zome check` runs, and what tests of every
/// model-building stage call. Every decision is exact (Z[φ] arithmetic); doubles are used only
/// for the broad phase that picks candidate pairs, with a margin, so they never decide validity.
/// See docs/validator.md for each check.
///
/// Violation kinds, in the order they are checked:
///   "empty"              the model has no panels
///   "panel-size"         a panel with other than 3 or 4 corners
///   "bad-index"          a panel corner that is not a node index
///   "repeated-corner"    a panel that lists one node twice
///   "duplicate-node"     two nodes at the same position
///   "unused-node"        a node that no panel uses
///   "non-strut-edge"     a panel edge that is not a Zome strut (colour/length/direction)
///   "non-planar"         a quad whose corners are not coplanar
///   "non-convex"         a planar panel that is not strictly convex (reflex or straight corner,
///                        adjacent parallel edges, self-crossing)
///   "not-in-panel-set"   a planar, strictly convex strut polygon that is not a panel of P
///   "non-manifold-edge"  an edge shared by more than two panels
///   "orientation"        two panels that use a shared edge in the same direction
///   "non-manifold-vertex" the panels around a node form more than one fan
///   "disconnected"       the panels form more than one edge-connected piece
///   "open-holes"         extra.openHoles is not a count (integer from 0 to the panel count)
///   "boundary-loops"     the boundary is not exactly 1 + H loops, H = extra.openHoles (default 0:
///                        a disk; H > 0: input holes larger than a panel left open, open_holes.hpp)
///   "euler"              V − E + F ≠ 1 − H (a disk has Euler characteristic 1)
///   "slot-conflict"      two struts of one node in the same slot
///   "node-in-strut"      a node strictly inside a strut
///   "intersection"       two panels that share more than a node or a common edge
///   "overflow"           an exact test overflowed 64-bit coefficients (absurdly large coordinates)
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "zome/model.hpp"
#include "zome/statistics.hpp"

namespace zome {

struct CheckOptions {
  /// Violations listed per kind; further ones are only counted (CheckReport::counts). Default 20, ≥ 1.
  size_t maxPerKind = 20;
  /// Require every panel to be one of the 29 + 118 panels of P (PanelTable::classify). Default true.
  bool requirePanelSet = true;
  /// @throws OptionsError naming the field and value.
  void validate() const;
};

/// One broken rule, with the panels and nodes (indices into the model) it concerns.
struct Violation {
  std::string kind;     ///< one of the kinds listed above
  std::string message;  ///< one line, names the indices, e.g. "panels 3 and 17 intersect (no shared node)"
  std::vector<int> panels, nodes;
};

struct CheckReport {
  std::vector<Violation> violations;     ///< at most maxPerKind of each kind, in check order
  std::map<std::string, size_t> counts;  ///< total number found per kind (including unlisted ones)
  ModelStatistics stats;                 ///< the model's figures (computed even when invalid)
  double seconds = 0;                    ///< wall time of the check

  bool ok() const { return counts.empty(); }
  /// Total number of violations found (listed or not).
  size_t total() const;
  /// {"valid": bool, "violation_count": n, "counts": {kind: n}, "violations": [{kind, message,
  /// panels, nodes}], "statistics": ModelStatistics::toJson(), "seconds": s}.
  nlohmann::json toJson() const;
};

/// Runs every check on `model`. Never throws for a malformed model: every problem becomes a
/// violation (a panel with a bad index or size is left out of the geometric checks).
/// @throws OptionsError if `options` is invalid.
CheckReport checkModel(const ZomeModel& model, const CheckOptions& options = {});

}  // namespace zome
