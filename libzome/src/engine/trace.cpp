#include "zome/trace.hpp"

#include <charconv>
#include <cmath>
#include <ostream>

#include "zome/error.hpp"

namespace zome {

using nlohmann::json;

json cornerJson(const GVec3& p) {
  const auto c = p.coefficients();
  return json::array({c[0], c[1], c[2], c[3], c[4], c[5]});
}

json panelJson(const std::vector<GVec3>& corners) {
  json a = json::array();
  for (const GVec3& p : corners) a.push_back(cornerJson(p));
  return a;
}

GVec3 cornerFromJson(const json& j) {
  if (!j.is_array() || j.size() != 6) throw InputError("a trace corner must be six integers [ax,bx,ay,by,az,bz]");
  std::array<int64_t, 6> c{};
  for (int i = 0; i < 6; ++i) {
    if (!j[i].is_number_integer()) throw InputError("a trace corner must be six integers [ax,bx,ay,by,az,bz]");
    c[i] = j[i].get<int64_t>();
  }
  return GVec3::fromCoefficients(c);
}

std::vector<GVec3> panelFromJson(const json& j) {
  if (!j.is_array()) throw InputError("a trace panel must be a list of corners");
  std::vector<GVec3> corners;
  corners.reserve(j.size());
  for (const json& c : j) corners.push_back(cornerFromJson(c));
  return corners;
}

namespace {
json number(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }
json point(const Eigen::Vector3d& p) { return json::array({p.x(), p.y(), p.z()}); }
json corners(const std::vector<GVec3>& pts) { return panelJson(pts); }

// The candidates are most of a trace: they are written as text directly (the same JSON the
// json library would write, shortest round-trip doubles), not built as json objects.
void put(std::string& out, long v) { out += std::to_string(v); }
void put(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}
void put(std::string& out, const GVec3& p) {
  const auto c = p.coefficients();
  out += '[';
  for (int i = 0; i < 6; ++i) {
    if (i) out += ',';
    out += std::to_string(c[i]);
  }
  out += ']';
}
template <class It>
void putCorners(std::string& out, It begin, It end) {
  out += '[';
  for (It it = begin; it != end; ++it) {
    if (it != begin) out += ',';
    put(out, *it);
  }
  out += ']';
}
// Stands for the candidates' text in the dumped record until it is spliced in.
constexpr const char* kCandidatesSlot = "@candidates@";
json panels(const std::vector<std::vector<GVec3>>& list) {
  json a = json::array();
  for (const auto& p : list) a.push_back(panelJson(p));
  return a;
}

Eigen::Vector3d latticeCentroid(const std::vector<GVec3>& corners) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const GVec3& v : corners) c += v.toDouble();
  return corners.empty() ? c : Eigen::Vector3d(c / double(corners.size()));
}
}  // namespace

TraceRecorder::TraceRecorder(std::ostream* out, bool keepInMemory, bool groupFiltered)
    : out_(out), keep_(keepInMemory), groupFiltered_(groupFiltered) {}

bool TraceRecorder::anchorFilter(PruneReason r) {
  return r == PruneReason::Orientation || r == PruneReason::Boundary || r == PruneReason::Distance;
}

TraceRecorder::~TraceRecorder() {
  try {
    flush();
  } catch (...) {  // a destructor must not throw; the stream's state tells the owner
  }
}

void TraceRecorder::store(json record, const std::string* candidates) {
  std::string line = record.dump();
  if (candidates) {
    const std::string slot = std::string("\"") + kCandidatesSlot + "\"";
    const size_t at = line.find(slot);
    if (at != std::string::npos) line.replace(at, slot.size(), "[" + *candidates + "]");
  }
  if (out_) *out_ << line << '\n';
  const std::string& type = record["type"].get_ref<const std::string&>();
  if (!keep_) {
    if (type == "repair") repairs_.back().line = -1;
    return;
  }
  const long at = (long)lines_.size();
  lines_.push_back(std::move(line));
  if (type == "fill") {
    const long k = record["index"].get<long>();
    if ((long)fillLine_.size() <= k) fillLine_.resize(k + 1, -1);
    fillLine_[k] = at;
  } else if (type == "initial") {
    initialLine_ = at;
  } else if (type == "repair") {
    repairs_.back().line = at;
  }
}

void TraceRecorder::closeStep() {
  if (open_.is_null()) return;
  // What became of the segment: filled, stopped by the boundary rule, repaired, or given up.
  std::string outcome = "filled";
  if (!open_["found"].get<bool>())
    outcome = !openRepairs_.empty() ? "repaired" : open_.contains("deadlock") ? "given up" : "boundary";
  open_["outcome"] = outcome;
  open_["filtered"] = filteredJson();
  open_["candidates"] = kCandidatesSlot;
  store(std::move(open_), &candidates_);
  open_ = nullptr;
  candidates_.clear();
  filtered_.clear();
  for (json& r : openRepairs_) store(std::move(r));
  openRepairs_.clear();
}

void TraceRecorder::flush() {
  std::lock_guard<std::mutex> lock(mutex_);
  closeStep();
  if (out_) out_->flush();
}

void TraceRecorder::openStep(long step, json segment) {
  closeStep();
  candidates_.clear();
  filtered_.clear();
  openIndex_ = step;
  open_ = json::object();
  open_["type"] = "fill";
  open_["index"] = step;
  open_["segment"] = std::move(segment);
  open_["completed"] = json::array();
  open_["cuts"] = json::object();
  for (int i = 0; i < kNumCutReasons; ++i) open_["cuts"][cutReasonName((CutReason)i)] = 0;
  open_["winner"] = {{"candidates", json::array()}, {"panels", json::array()}};
  open_["found"] = false;
  open_["finished"] = json::array();
}

bool TraceRecorder::ensureOpen(long step) {
  // A step without a segment event (a symmetry chain end grows its own fill): a record of its own.
  if (!open_.is_null() && openIndex_ == step) return true;
  openStep(step, {{"nodes", json::array()}, {"angles", json::array()}, {"g", json::array()}, {"rule", "symmetry chain"}});
  return true;
}

void TraceRecorder::segmentChosen(const SegmentEvent& e) {
  std::lock_guard<std::mutex> lock(mutex_);
  json seg;
  seg["nodes"] = corners(e.positions);
  seg["angles"] = e.angles;
  seg["g"] = e.g;
  seg["rule"] = segmentRuleName(e.rule);
  seg["kind"] = segmentKindName(e.kind);
  seg["ids"] = e.nodes;
  seg["popped"] = e.poppedNode;
  openStep(e.step, std::move(seg));
}

void TraceRecorder::candidateTried(const CandidateEvent& e) {
  std::lock_guard<std::mutex> lock(mutex_);
  ensureOpen(e.step);
  if (groupFiltered_ && anchorFilter(e.reason)) {
    ++filtered_[{e.parent, e.depth, e.strut, (int)e.reason}];
    return;
  }
  std::string& o = candidates_;
  if (!o.empty()) o += ',';
  o += "{\"id\":";
  put(o, e.id);
  o += ",\"parent\":";
  put(o, e.parent);
  o += ",\"depth\":";
  put(o, (long)e.depth);
  o += ",\"strut\":";
  put(o, (long)e.strut);
  o += ",\"placement\":";
  put(o, (long)e.placement);
  o += ",\"corners\":";
  putCorners(o, e.positions.begin(), e.positions.begin() + e.corners);
  o += ",\"cost\":";
  put(o, e.cost);
  o += ",\"fillCost\":";
  put(o, e.fillCost);
  o += ",\"reason\":\"";
  o += e.reason == PruneReason::None ? "accepted" : pruneReasonName(e.reason);
  o += "\",\"collidedWith\":";
  const Collision& h = e.collidedWith;
  if (h.kind == Collision::Kind::None) {
    o += "null}";
    return;
  }
  o += "{\"kind\":\"";
  o += collisionKindName(h.kind);
  o += "\",\"ids\":[";
  put(o, (long)h.ids[0]);
  if (h.kind == Collision::Kind::Strut) {
    o += ',';
    put(o, (long)h.ids[1]);
  }
  o += "],\"corners\":";
  putCorners(o, h.corners.begin(), h.corners.end());
  o += ",\"candidate\":";
  put(o, h.candidate);
  o += "}}";
}

json TraceRecorder::filteredJson() const {
  json a = json::array();
  for (const auto& f : filtered_)
    a.push_back({{"parent", f.first[0]},
                 {"depth", f.first[1]},
                 {"strut", f.first[2]},
                 {"reason", pruneReasonName((PruneReason)f.first[3])},
                 {"count", f.second}});
  return a;
}

json TraceRecorder::openRecord() const {
  json r = open_;
  r["candidates"] = json::parse("[" + candidates_ + "]");
  r["filtered"] = filteredJson();
  return r;
}

void TraceRecorder::fillCompleted(const CompletedFillEvent& e) {
  std::lock_guard<std::mutex> lock(mutex_);
  ensureOpen(e.step);
  open_["completed"].push_back({{"candidates", e.candidates},
                                {"rawCost", number(e.rawCost)},
                                {"minAngle", e.minAngle},
                                {"maxAngle", e.maxAngle},
                                {"penalty", number(e.penalty)},
                                {"cost", number(e.cost)},
                                {"newBest", e.newBest}});
}

void TraceRecorder::fillSearched(const SearchEvent& e) {
  std::lock_guard<std::mutex> lock(mutex_);
  ensureOpen(e.step);
  json cuts = json::object();
  for (int i = 0; i < kNumCutReasons; ++i) cuts[cutReasonName((CutReason)i)] = e.cuts[i];
  open_["cuts"] = std::move(cuts);
  open_["found"] = e.found;
  open_["examined"] = e.candidates;
  open_["budgetExhausted"] = e.budgetExhausted;
  if (e.found) {
    open_["winner"]["candidates"] = e.winner;
    open_["winner"]["cost"] = number(e.cost);
    open_["winner"]["rawCost"] = number(e.rawCost);
  }
}

void TraceRecorder::fillCommitted(const FillEvent& e) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (e.initial) {
    closeStep();
    store({{"type", "initial"}, {"panels", panels(e.corners)}, {"panelIds", e.panels}, {"cost", number(e.cost)}});
    return;
  }
  ensureOpen(e.step);
  // A panel whose centre lies in the gap an earlier repair opened is part of that repair's refill.
  for (const auto& corners : e.corners) {
    const Eigen::Vector3d centre = latticeCentroid(corners);
    for (Repair& r : repairs_)
      if ((centre - r.gapCentre).norm() <= r.gapRadius) r.refilledPanels.push_back(panelJson(corners));
  }
  open_["found"] = true;
  open_["winner"]["panels"] = panels(e.corners);
  open_["winner"]["panelIds"] = e.panels;
  open_["winner"]["newNodes"] = e.newNodes;
}

void TraceRecorder::deadlock(const DeadlockEvent& e) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (open_.is_null()) return;
  json d{{"where", point(e.where)}, {"kind", deadlockKindName(e.kind)}};
  // A deadlock where an earlier repair deleted panels: that repair's refill did not succeed.
  json after = json::array();
  for (size_t i = 0; i < repairs_.size(); ++i)
    if ((repairs_[i].where - e.where).norm() <= repairs_[i].reach) {
      repairs_[i].failed = true;
      after.push_back((long)i + 1);
    }
  d["afterRepairs"] = std::move(after);
  json pruned = json::object();
  for (int i = 1; i < kNumPruneReasons; ++i) pruned[pruneReasonName((PruneReason)i)] = e.pruned[i];
  d["pruned"] = std::move(pruned);
  open_["deadlock"] = std::move(d);
}

void TraceRecorder::repaired(const RepairEvent& e) {
  std::lock_guard<std::mutex> lock(mutex_);
  // The grower escalates a repair within two longest struts of an earlier one (level·longest =
  // radius), so a later deadlock that near, or inside the radius, means this refill failed.
  Repair repair{-1, e.where, std::max(e.radius, 2.0 * e.radius / std::max(1, e.level)), false};
  // The gap, in lattice units: the removed panels' corners, their centre and farthest corner.
  std::vector<GVec3> removedCorners;
  for (const auto& panel : e.removedCorners) removedCorners.insert(removedCorners.end(), panel.begin(), panel.end());
  repair.gapCentre = latticeCentroid(removedCorners);
  for (const GVec3& v : removedCorners) repair.gapRadius = std::max(repair.gapRadius, (v.toDouble() - repair.gapCentre).norm());
  repairs_.push_back(std::move(repair));
  openRepairs_.push_back({{"type", "repair"},
                          {"index", e.step},
                          {"repair", e.repair},
                          {"level", e.level},
                          {"radius", e.radius},
                          {"where", point(e.where)},
                          {"removed", panels(e.removedCorners)},
                          {"removedIds", e.removedPanels},
                          {"reopened", corners(e.reopenedPositions)},
                          {"reopenedIds", e.reopened},
                          {"refilled", nullptr},
                          {"kind", deadlockKindName(e.kind)}});
}

void TraceRecorder::trianglesMerged(const MergeEvent& e) {
  std::lock_guard<std::mutex> lock(mutex_);
  closeStep();  // after the last step's record
  json removedIds = json::array();
  for (const auto& pair : e.removedPanels) removedIds.push_back({pair[0], pair[1]});
  store({{"type", "merge"},
         {"index", e.step},
         {"removed", panels(e.removedCorners)},
         {"removedIds", std::move(removedIds)},
         {"added", panels(e.corners)},
         {"addedIds", e.panels}});
}

void TraceRecorder::repairRefused(const RepairRefusedEvent& e) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (open_.is_null()) return;
  open_["refused"] = {{"reason", e.reason}, {"level", e.level}, {"where", point(e.where)}};
}

void TraceRecorder::nodeFinished(const FinishedEvent& e) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (open_.is_null()) return;
  open_["finished"].push_back({{"node", e.node},
                               {"position", cornerJson(e.position)},
                               {"where", point(e.where)},
                               {"boundary", e.boundary},
                               {"interior", e.interior},
                               {"rimDistance", number(e.rimDistance)}});
}

void TraceRecorder::finished(const ProgressEvent&, const std::string&) {
  std::lock_guard<std::mutex> lock(mutex_);
  closeStep();
  // Now the refill outcome of every repair is known (for the records in memory; the stream got
  // "refilled": null and the later deadlocks' "afterRepairs").
  for (const Repair& r : repairs_) {
    if (r.line < 0) continue;
    json j = json::parse(lines_[r.line]);
    j["refilled"] = !r.failed;
    j["refilledPanels"] = r.refilledPanels;
    lines_[r.line] = j.dump();
  }
  if (out_) out_->flush();
}

long TraceRecorder::fillCount() const {
  std::lock_guard<std::mutex> lock(mutex_);
  long n = (long)fillLine_.size();
  if (!open_.is_null()) n = std::max(n, open_["index"].get<long>() + 1);
  return n;
}

json TraceRecorder::record(long k) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!open_.is_null() && open_["index"].get<long>() == k) return openRecord();
  if (k < 0 || k >= (long)fillLine_.size() || fillLine_[k] < 0) return nullptr;
  return json::parse(lines_[fillLine_[k]]);
}

json TraceRecorder::initial() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return initialLine_ < 0 ? json(nullptr) : json::parse(lines_[initialLine_]);
}

std::vector<json> TraceRecorder::repairs() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<json> out;
  for (const Repair& r : repairs_)
    if (r.line >= 0) out.push_back(json::parse(lines_[r.line]));
  for (const json& r : openRepairs_) out.push_back(r);
  return out;
}

std::vector<json> TraceRecorder::records() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<json> out;
  for (const std::string& l : lines_) out.push_back(json::parse(l));
  if (!open_.is_null()) out.push_back(openRecord());
  for (const json& r : openRepairs_) out.push_back(r);
  return out;
}

}  // namespace zome
