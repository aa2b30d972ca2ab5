#pragma once
/// @file trace.hpp
/// The search trace: an Observer that turns the engine's events into JSON records, one per line
/// (`zome rationalize --trace T.jsonl`, the studio's step-through debugger and deadlock
/// inspector). The keys are fixed (docs/engine.md, "The search trace"); every line has "type":
///   "initial": {"panels"}                                   the initial panel
///   "fill":    {"index", "segment"{"nodes","angles","g","rule"}, "candidates"[{"id","parent",
///               "depth","placement","corners","cost","fillCost","reason","collidedWith"}],
///               "cuts"{reason: count}, "winner"{"candidates","panels"}}   one per grow step
///   "repair":  {"level", "removed", "reopened", "kind"}     one per deadlock repair
///   "merge":   {"removed", "added"}                         the triangle pairs made quads, after the last step
/// A panel is its list of corners, a corner a node's exact coordinates [ax,bx,ay,by,az,bz] as in
/// .zome.json, so the initial panels plus every winner's minus every repair's removed ones (and
/// the merge's removed triangles plus its quads) are exactly the model's panels. Further keys (documented there) carry what the GUI shows besides.
#include <array>
#include <iosfwd>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "zome/events.hpp"

namespace zome {

/// A corner as in .zome.json: [ax, bx, ay, by, az, bz].
nlohmann::json cornerJson(const GVec3& p);
/// A panel: its corners in order.
nlohmann::json panelJson(const std::vector<GVec3>& corners);
/// The inverse of cornerJson. @throws InputError if `j` is not six integers.
GVec3 cornerFromJson(const nlohmann::json& j);
/// The inverse of panelJson (a list of corners, e.g. a candidate's "corners" or one of a winner's
/// "panels"). @throws InputError if `j` is not a list of corners.
std::vector<GVec3> panelFromJson(const nlohmann::json& j);

class TraceRecorder : public Observer {
public:
  /// @param out receives each record as one line once it is complete (may be nullptr).
  /// @param keepInMemory keep the records (as compact text) for record(), records(), ...
  /// @param groupFiltered candidates refused by the anchor-only filters (orientation, boundary,
  ///   distance: about nine in ten, never costed) go to "filtered" as counted groups per
  ///   (parent, depth, strut, reason) instead of one entry each in "candidates".
  explicit TraceRecorder(std::ostream* out = nullptr, bool keepInMemory = true, bool groupFiltered = true);
  ~TraceRecorder() override;

  bool wantsCandidates() const override { return true; }
  void segmentChosen(const SegmentEvent& e) override;
  void candidateTried(const CandidateEvent& e) override;
  void fillCompleted(const CompletedFillEvent& e) override;
  void fillSearched(const SearchEvent& e) override;
  void fillCommitted(const FillEvent& e) override;
  void deadlock(const DeadlockEvent& e) override;
  void repaired(const RepairEvent& e) override;
  void repairRefused(const RepairRefusedEvent& e) override;
  void trianglesMerged(const MergeEvent& e) override;
  void nodeFinished(const FinishedEvent& e) override;
  void finished(const ProgressEvent& e, const std::string& reason) override;

  /// Fill records so far (fills 0 … fillCount()−1; the last one may still be open).
  long fillCount() const;
  /// The record of fill k (grow step k), null if there is none. Safe from another thread.
  nlohmann::json record(long k) const;
  /// The "initial" record (null before the initial panel).
  nlohmann::json initial() const;
  /// Every "repair" record so far, in order; "refilled" and "refilledPanels" (the later panels
  /// centred in the gap it opened) are known once the run has finished.
  std::vector<nlohmann::json> repairs() const;
  /// Every record in file order (the open one last).
  std::vector<nlohmann::json> records() const;
  /// Closes the open step's records (writes them to the stream); finished() does it too.
  void flush();

private:
  // With mutex_ held:
  void closeStep();
  void openStep(long step, nlohmann::json segment);
  bool ensureOpen(long step);
  void store(nlohmann::json record, const std::string* candidates = nullptr);
  nlohmann::json filteredJson() const;
  nlohmann::json openRecord() const;
  static bool anchorFilter(PruneReason r);

  std::ostream* out_;
  bool keep_, groupFiltered_;
  mutable std::mutex mutex_;
  std::vector<std::string> lines_;  // complete records, compact
  std::vector<long> fillLine_;      // line of fill k
  long initialLine_ = -1;
  struct Repair {
    long line = -1;
    Eigen::Vector3d where;
    double reach = 0;  // a later deadlock this close means the refill failed
    bool failed = false;
    Eigen::Vector3d gapCentre = Eigen::Vector3d::Zero();  // lattice units
    double gapRadius = 0;
    nlohmann::json refilledPanels = nlohmann::json::array();  // later panels centred in the gap
  };
  std::vector<Repair> repairs_;
  nlohmann::json open_;                  // the current step's fill record (null when closed)
  long openIndex_ = -1;                  // ... its index
  std::string candidates_;               // ... its candidates, as JSON text without the brackets
  std::map<std::array<long, 4>, long> filtered_;  // ... its filtered groups: (parent, depth, strut, reason) → count
  std::vector<nlohmann::json> openRepairs_;
};

}  // namespace zome
