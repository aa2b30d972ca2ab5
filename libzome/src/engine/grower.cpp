#include "zome/grower.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "zome/angles.hpp"
#include "zome/boundary_rule.hpp"
#include "zome/checkpoint.hpp"
#include "zome/error.hpp"
#include "zome/optfill.hpp"
#include "zome/panels.hpp"
#include "zome/repair.hpp"
#include "zome/surface_cache.hpp"
#include "zome/symmetry.hpp"
#include "local_improvement.hpp"
#include "triangle_merge.hpp"
#include "symmetric_growth.hpp"

namespace zome {

namespace {
double now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

void setThreads(int threads) {
#ifdef _OPENMP
  if (threads > 0) omp_set_num_threads(threads);
#else
  (void)threads;
#endif
}
}  // namespace

Grower::Grower(const SurfaceQuery& surface, const GrowOptions& options, Observer* observer)
    : surface_(surface), options_(options), observer_(observer) {
  options_.validate();
  transform_.scale = options_.b0World / Lattice::b0Length();
  transform_.rotation = options_.rotation;
  transform_.translation = options_.start;
  CostOptions co;
  co.alpha = options_.alpha;
  co.samplesPerEdge = options_.costSamples;
  cache_ = std::make_unique<SurfaceCache>(surface_, transform_, options_.b0World, co, projectionLimit(options_));
  cache_->setHalfSpace(options_.symmetric);
}

Grower::~Grower() = default;

void Grower::push(int v) {
  const size_t n = (size_t)Z_.nodeCount();
  if (version_.size() < n) {
    version_.resize(n, 0);
    finished_.resize(n, 0);
    attempts_.resize(n, 0);
  }
  if (!Z_.onFront(v) || finished_[v]) return;
  // Symmetry mode: of the symmetry nodes only the two chain ends are queued.
  if (options_.symmetric && onMirror(Z_.position(v)) && !SymmetricGrowth::isChainEnd(Z_, v)) return;
  ++version_[v];
  heap_.push_back({cache_->at(Z_.position(v)).field, v, version_[v]});
  std::push_heap(heap_.begin(), heap_.end(), std::greater<Entry>());
}

int Grower::pop() {
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<Entry>());
    const Entry e = heap_.back();
    heap_.pop_back();
    if (e.version != version_[e.node] || !Z_.onFront(e.node) || finished_[e.node]) continue;
    return e.node;
  }
  return -1;
}

double Grower::angle(int v) {
  const int p = Z_.frontPrev(v), n = Z_.frontNext(v);
  ZOME_ASSERT(p >= 0 && n >= 0, "angle of a node that is not on the front");
  return frontAngle(cache_->world(Z_.position(p)), cache_->world(Z_.position(v)), cache_->world(Z_.position(n)),
                    cache_->at(Z_.position(v)).normal);
}

std::vector<int> Grower::segmentFor(int v, SegmentKind* kind, SegmentRule* rule) {
  const int fs = Z_.frontSize();
  // Symmetry nodes stay on the front (the chain): never an inner node of a segment.
  auto isFinished = [&](int x) {
    return (x < (int)finished_.size() && finished_[x]) || (options_.symmetric && onMirror(Z_.position(x)));
  };
  auto concave = [&](int x) { return !isFinished(x) && angle(x) < kHalfTurnDeg; };
  int centre = v;
  const double av = angle(v);
  if (av >= kHalfTurnDeg) {
    const int p = Z_.frontPrev(v), n = Z_.frontNext(v);
    const bool cp = concave(p), cn = fs > 3 && concave(n);
    if (!cp && !cn) {
      if (kind) *kind = SegmentKind::Convex;
      if (rule) *rule = SegmentRule::Convex;
      return {p, v, n};
    }
    if (rule) *rule = SegmentRule::ConvexBesideConcave;
    if (cp && cn) centre = angle(p) <= angle(n) ? p : n;
    else centre = cp ? p : n;
  }
  if (kind) *kind = SegmentKind::Concave;
  if (rule && av < kHalfTurnDeg) *rule = SegmentRule::Concave;
  // Concave segment around `centre`: grow both ways over concave nodes while Σ A < 360°.
  std::vector<int> inner{centre};
  double sum = angle(centre);
  int left = Z_.frontPrev(centre), right = Z_.frontNext(centre);
  bool grew = true;
  while (grew && (int)inner.size() + 2 < fs) {
    grew = false;
    if (concave(left) && sum + angle(left) < kFullTurnDeg && left != right) {
      sum += angle(left);
      inner.insert(inner.begin(), left);
      left = Z_.frontPrev(left);
      grew = true;
    }
    if ((int)inner.size() + 2 >= fs) break;
    if (concave(right) && sum + angle(right) < kFullTurnDeg && left != right) {
      sum += angle(right);
      inner.push_back(right);
      right = Z_.frontNext(right);
      grew = true;
    }
  }
  std::vector<int> seg{left};
  seg.insert(seg.end(), inner.begin(), inner.end());
  seg.push_back(right);
  return seg;
}

void Grower::placeInitialPanel() {
  if (options_.symmetric) return SymmetricGrowth::placeInitialPanel(*this);
  const PanelTable& T = PanelTable::instance();
  const SurfacePoint& sp0 = cache_->at(GVec3{});
  // Candidates: every placement of every strut with its start node at the start point that is
  // nearly tangent (the best fit always is); the cheapest that satisfies the boundary rule.
  auto candidates = [&](double cosTilt) {
    std::vector<std::pair<int, int>> out;
    for (int s = 0; s < kNumStruts; ++s) {
      const auto& places = T.placements(Strut::fromId(s));
      for (int i = 0; i < (int)places.size(); ++i) {
        const Eigen::Vector3d n = transform_.applyDirection(places[i].normal.toDouble()).normalized();
        if (n.dot(sp0.normal) < cosTilt) continue;
        out.emplace_back(s, i);
      }
    }
    return out;
  };
  if (placeInitialFrom(candidates, [](int, int, double cost) { return cost; })) return;
  throw InputError("no Zome panel fits the surface at the start point (" + std::to_string(options_.start.x()) + ", " +
                   std::to_string(options_.start.y()) + ", " + std::to_string(options_.start.z()) +
                   "); the scale may be too large for the surface, or the start lies on its rim");
}

bool Grower::placeInitialFrom(const InitialCandidates& candidates, const InitialScore& score) {
  const PanelTable& T = PanelTable::instance();
  const GVec3 origin{};
  for (double tilt : {30.0, options_.maxTiltDeg}) {
    std::vector<SurfaceCache::CostRequest> req;
    std::vector<GVec3> pts;
    for (const auto& c : candidates(std::cos(tilt * kDegToRad))) {
      req.push_back({origin, c.first, c.second});
      const Placement& pl = T.placements(Strut::fromId(c.first))[c.second];
      for (int j = 1; j < pl.corners; ++j) pts.push_back(pl.offset[j]);
    }
    cache_->prefetch(pts);
    // The boundary rule on every corner but the start, away from the rim (the growth starts
    // inside S), then on the panel's samples.
    std::vector<SurfaceCache::CostRequest> ok;
    for (const auto& r : req) {
      const Placement& pl = T.placements(Strut::fromId(r.strut))[r.placement];
      bool admissible = true;
      for (int j = 1; j < pl.corners && admissible; ++j)
        admissible = nodeVerdict(cache_->at(pl.offset[j]), options_, /*rimAllowed=*/false) == PruneReason::None;
      if (admissible) ok.push_back(r);
    }
    cache_->prefetchCosts(ok);
    double best = std::numeric_limits<double>::infinity();
    const SurfaceCache::CostRequest* pick = nullptr;
    for (const auto& r : ok) {
      const PanelFit f = cache_->fit(origin, r.strut, r.placement);
      if (!panelAdmissible(f, options_)) continue;
      const double c = score(r.strut, r.placement, f.cost);
      // strict: ties keep the first (strut id, placement index) order; the grid only for a new best
      if (!(c < best) || !cache_->gridAdmissible(origin, r.strut, r.placement, options_)) continue;
      best = c;
      pick = &r;
    }
    stats_.candidates += (long)req.size();
    if (!pick) continue;
    const Placement& pl = T.placements(Strut::fromId(pick->strut))[pick->placement];
    std::vector<GVec3> corners(pl.offset.begin(), pl.offset.begin() + pl.corners);
    std::vector<int> created;
    const int id = Z_.addPanel(corners, pl.panelClass, &created);
    ++stats_.fills;
    for (int v : created) push(v);
    if (observer_) {
      FillEvent e;
      e.step = stats_.steps;
      e.panels = {id};
      e.corners = {corners};
      e.newNodes = created;
      e.cost = best;
      e.candidates = (long)req.size();
      e.initial = true;
      observer_->fillCommitted(e);
    }
    return true;
  }
  return false;
}

void Grower::finishNodes(const std::vector<int>& nodes, bool boundary) {
  for (int v : nodes) {
    if (v < 0 || v >= (int)finished_.size() || finished_[v]) continue;
    finished_[v] = 1;
    ++attempts_[v];
    const double rim = cache_->at(Z_.position(v)).rimDistance;
    // A hole: a node left on the front away from where the model ends (whatever the reason).
    const bool hole = !atModelEnd({v});
    if (boundary) ++stats_.finishedBoundary;
    else ++stats_.finishedGivenUp;
    if (hole) ++stats_.finishedInterior;
    if (observer_) {
      FinishedEvent e;
      e.step = stats_.steps;
      e.node = v;
      e.position = Z_.position(v);
      e.boundary = boundary;
      e.rimDistance = rim;
      e.where = transform_.apply(Z_.position(v).toDouble());
      e.interior = hole;
      observer_->nodeFinished(e);
    }
  }
}

double Grower::longestStrutAt(const std::vector<int>& nodes) const {
  double around = 0;
  for (int v : nodes)
    for (int p : Z_.panelsAt(v)) {
      const std::vector<GVec3> q = Z_.corners(p);
      for (size_t i = 0; i < q.size(); ++i)
        if (q[i] == Z_.position(v)) {
          const Eigen::Vector3d a = q[i].toDouble();
          around = std::max({around, (q[(i + 1) % q.size()].toDouble() - a).norm(),
                             (q[(i + q.size() - 1) % q.size()].toDouble() - a).norm()});
        }
    }
  return around;
}

bool Grower::repair(const std::vector<int>& segment, DeadlockKind kind) {
  const double longest = Lattice::instance().longestStrut();
  std::vector<GVec3> centres;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int v : segment) {
    centres.push_back(Z_.position(v));
    c += Z_.position(v).toDouble();
  }
  c /= (double)segment.size();
  auto refuse = [&](int level, const char* reason) {
    if (observer_) {
      RepairRefusedEvent e;
      e.step = stats_.steps - 1;
      e.segment = segment;
      e.where = transform_.apply(c);
      e.level = level;
      e.reason = reason;
      observer_->repairRefused(e);
    }
    return false;
  };
  if (stats_.repairs >= options_.maxRepairs) return refuse(1, "repair limit");
  if (options_.symmetric && SymmetricGrowth::repairMayTouchChain(*this, segment)) return refuse(1, "symmetry chain");
  // Tagged places: a problem near an earlier repair gets a larger radius (1×, 2×, … longest strut).
  int level = 1;
  Tag* tag = nullptr;
  for (Tag& t : tags_)
    if ((t.where.toDouble() - c).norm() <= 2.0 * longest) {
      tag = &t;
      break;
    }
  if (tag) level = tag->level + 1;
  if (level > options_.maxRepairLevel) return refuse(level, "level limit");
  if (tag) tag->level = level;
  else tags_.push_back({Z_.position(segment[segment.size() / 2]), level});
  // §3.6: "a small radius (e.g. 1x longest strut) around the nodes of the non-fillable segment":
  // the longest strut at the segment's nodes, not the longest of the system (b2, 2.6 b0), which
  // cleared most of a coarse model (a 100-panel cow head lost 84 panels to two repairs).
  double around = longestStrutAt(segment);
  if (!(around > 0)) around = longest;
  const double radius = level * around;
  // The bad configuration includes the part of Z the segment ran into: front nodes within one
  // such strut of an inner node that are not its front neighbours (two fronts meeting in a slit).
  const std::vector<int> loop = Z_.frontLoop();
  for (size_t k = 1; k + 1 < segment.size(); ++k) {
    const Eigen::Vector3d x = Z_.position(segment[k]).toDouble();
    for (int y : loop) {
      if (std::find(segment.begin(), segment.end(), y) != segment.end()) continue;
      if (y == Z_.frontPrev(segment.front()) || y == Z_.frontNext(segment.back())) continue;
      if ((Z_.position(y).toDouble() - x).norm() <= around) centres.push_back(Z_.position(y));
    }
  }
  // A bite, not a clearing: at most kRepairPanelsPerLevel panels per level, nearest first (a
  // refill that fails again leaves what was removed uncovered).
  const std::vector<RemovedPanel> removed = peelAround(Z_, centres, radius, kRepairPanelsPerLevel * level);
  if (removed.empty()) return refuse(level, "nothing to remove");
  // The growth is deterministic: left free, the refill of the gap rebuilds the same segment and
  // fails again in the same way at every level of the ladder (seen on the bunny head: the same
  // segment, to the lattice point, four times). So no refill may build its front edges again.
  for (size_t i = 0; i + 1 < segment.size(); ++i) refused_.add(Z_.position(segment[i]), Z_.position(segment[i + 1]));
  ++stats_.repairs;
  stats_.panelsRemoved += (int)removed.size();
  RepairRecord rec;
  rec.step = stats_.steps - 1;  // the step whose fill deadlocked
  rec.where = transform_.apply(c);
  rec.radius = radius * transform_.scale;
  rec.level = level;
  rec.panelsRemoved = (int)removed.size();
  rec.kind = kind;
  repairs_.push_back(rec);
  // Re-open the front around the hole.
  std::vector<int> reopened;
  for (const RemovedPanel& r : removed)
    for (const GVec3& p : r.corners) {
      const int v = Z_.findNode(p);
      if (v >= 0 && Z_.onFront(v)) {
        if (v < (int)finished_.size()) finished_[v] = 0;
        push(v);
        reopened.push_back(v);
      }
    }
  for (int v : segment)
    if (Z_.onFront(v)) {
      finished_[v] = 0;
      push(v);
      reopened.push_back(v);
    }
  if (observer_) {
    RepairEvent e;
    e.step = rec.step;
    e.repair = stats_.repairs;
    e.where = rec.where;
    e.radius = rec.radius;
    e.level = level;
    e.kind = rec.kind;
    for (const RemovedPanel& r : removed) {
      e.removedPanels.push_back(r.id);
      e.removedCorners.push_back(r.corners);
    }
    for (int v : reopened)
      if (std::find(e.reopened.begin(), e.reopened.end(), v) == e.reopened.end()) {
        e.reopened.push_back(v);
        e.reopenedPositions.push_back(Z_.position(v));
      }
    observer_->repaired(e);
  }
  return true;
}

void Grower::emitProgress(bool force) {
  if (!observer_) return;
  const double t = now();
  if (!force && lastProgress_ >= 0 && t - lastProgress_ < options_.progressInterval) return;
  lastProgress_ = t;
  ProgressEvent e;
  e.step = stats_.steps;
  e.faces = Z_.livePanels();
  e.frontSize = Z_.frontSize();
  e.queueSize = (int)heap_.size();
  e.fixes = stats_.repairs;
  e.elapsed = stats_.seconds;
  observer_->progress(e);
}

bool Grower::atModelEnd(const std::vector<int>& inner) {
  // The model ends only where S does (its rim) or, in symmetry mode, at the mirror plane: a
  // failed fill stops there when one of its inner nodes is within kInteriorRimDistance · b0 of ∂S
  // along S, or of Σ. Elsewhere no reason of the search (boundary or distance prunes happen
  // everywhere: hundreds of placements point every way) makes it the end: it is a deadlock.
  const double reach = kInteriorRimDistance * options_.b0World;
  for (int v : inner) {
    if (inRimBand(cache_->at(Z_.position(v)), options_)) return true;
    if (options_.symmetric && std::abs(Z_.position(v).x.toDouble()) * transform_.scale <= reach) return true;
  }
  return false;
}

int Grower::interiorFrontNodes() {
  int n = 0;
  for (int v : Z_.frontLoop()) n += !atModelEnd({v});
  return n;
}

bool Grower::step() {
  if (done_) return false;
  const double t0 = now();
  setThreads(threadSource_ ? threadSource_->load() : options_.threads);
  struct Timer {
    GrowStats& s;
    double t0;
    SurfaceCache& c;
    ~Timer() {
      s.seconds += now() - t0;
      s.projections = c.projections();
      s.costEvaluations = c.costEvaluations();
    }
  } timer{stats_, t0, *cache_};
  if (!started_) {
    replayed(StepKind::Initial, -1);
    placeInitialPanel();
    started_ = true;
    logStep(StepKind::Initial, -1);
    emitProgress(false);
    return true;
  }
  const int v = Z_.livePanels() >= options_.maxPanels ? -1 : pop();
  if (v < 0) {
    done_ = true;
    stats_.openHoles = interiorFrontNodes();
    return false;
  }
  if (options_.symmetric && onMirror(Z_.position(v))) {  // a chain end (symmetry mode)
    replayed(StepKind::ChainEnd, v);  // searched again on resume
    SymmetricGrowth::growChainEnd(*this, v);
    logStep(StepKind::ChainEnd, v);
    emitProgress(false);
    return true;
  }
  SegmentKind kind;
  SegmentRule rule;
  const std::vector<int> seg = segmentFor(v, &kind, &rule);
  const long step = stats_.steps++;
  if (observer_) {
    SegmentEvent e;
    e.step = step;
    e.poppedNode = v;
    e.kind = kind;
    e.rule = rule;
    e.nodes = seg;
    for (int x : seg) {
      e.positions.push_back(Z_.position(x));
      e.angles.push_back(angle(x));
      e.g.push_back(cache_->at(Z_.position(x)).field);
    }
    observer_->segmentChosen(e);
  }
  // On resume the logged outcome of this search is used instead of searching (checkpoint.hpp).
  const StepRecord* logged = replayed(StepKind::Fill, v);
  FillResult r;
  if (logged) {
    r.found = logged->kind == StepKind::Fill;
    r.panels = logged->panels;
    r.candidates = logged->candidates;
    r.pruned = logged->pruned;
    r.budgetExhausted = logged->budgetExhausted;
    r.branchingCut = logged->branchingCut;
    r.noFirstPanel = logged->noFirstPanel;
  } else {
    r = optFill(Z_, seg, *cache_, options_, observer_, step, &refused_);
  }
  StepKind outcome = StepKind::Fill;
  const std::vector<int> inner(seg.begin() + 1, seg.end() - 1);
  stats_.candidates += r.candidates;
  for (int i = 0; i < kNumPruneReasons; ++i) stats_.pruned[i] += r.pruned[i];
  if (r.budgetExhausted) ++stats_.budgetExhausted;
  if (r.branchingCut) ++stats_.branchingCut;
  if (observer_) {
    SearchEvent e;
    e.step = step;
    e.found = r.found;
    e.cost = r.found ? r.cost : 0;
    e.rawCost = r.rawCost;
    e.candidates = r.candidates;
    e.pruned = r.pruned;
    e.cuts = r.cuts;
    e.winner = r.winner;
    e.budgetExhausted = r.budgetExhausted;
    observer_->fillSearched(e);
  }
  if (r.found) {
    FillEvent e;
    e.step = step;
    e.cost = r.cost;
    e.candidates = r.candidates;
    e.coveredNodes = inner;
    for (const PlannedPanel& p : r.panels) {
      std::vector<int> created;
      e.panels.push_back(Z_.addPanel(p.corners, p.panelClass, &created));
      e.corners.push_back(p.corners);
      e.newNodes.insert(e.newNodes.end(), created.begin(), created.end());
    }
    ++stats_.fills;
    // The ends of the segment changed their front neighbourhood: let them try again.
    for (int x : {seg.front(), seg.back()}) {
      if (x < (int)finished_.size() && finished_[x] && attempts_[x] < options_.maxAttemptsPerNode) finished_[x] = 0;
      push(x);
    }
    for (int x : e.newNodes) push(x);
    if (observer_) observer_->fillCommitted(e);
  } else if (atModelEnd(inner) &&
             (r.pruned[(int)PruneReason::Boundary] > 0 || r.pruned[(int)PruneReason::Distance] > 0)) {
    outcome = StepKind::Boundary;
    finishNodes(inner, true);
  } else {
    ++stats_.deadlocks;
    const DeadlockKind why = r.budgetExhausted ? DeadlockKind::Budget
                             : r.noFirstPanel  ? DeadlockKind::NoFirstPanel
                                               : DeadlockKind::Exhausted;
    ++stats_.deadlockKinds[(int)why];
    if (observer_) {
      DeadlockEvent e;
      e.step = step;
      e.kind = why;
      e.segment = seg;
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (int x : seg) c += Z_.position(x).toDouble();
      e.where = transform_.apply(Eigen::Vector3d(c / (double)seg.size()));
      e.pruned = r.pruned;
      observer_->deadlock(e);
    }
    outcome = StepKind::Repair;
    if (!repair(seg, why)) {
      outcome = StepKind::GiveUp;
      finishNodes(inner, false);
    }
  }
  // A node that failed but was not finished (e.g. popped convex node whose neighbour's segment
  // failed) must not spin: count the attempt.
  if (!r.found && Z_.onFront(v) && !finished_[v]) {
    if (++attempts_[v] >= options_.maxAttemptsPerNode) finishNodes({v}, false);
    else push(v);
  }
  if (logged && logged->kind != outcome)
    throw InputError("the checkpoint does not match this run at step " + std::to_string(step) +
                     " (the logged outcome differs): it was written for another input, options or engine version");
  if (log_) {
    StepRecord rec;
    rec.kind = outcome;
    rec.node = v;
    rec.candidates = r.candidates;
    rec.pruned = r.pruned;
    rec.budgetExhausted = r.budgetExhausted;
    rec.branchingCut = r.branchingCut;
    rec.noFirstPanel = r.noFirstPanel;
    if (r.found)
      for (const PlannedPanel& p : r.panels) rec.panels.push_back({p.corners, p.panelClass});
    log_->append(std::move(rec));
  }
  emitProgress(false);
  return true;
}

const StepRecord* Grower::replayed(StepKind kind, int node) {
  if (!replay_ || replayAt_ >= replay_->size()) return nullptr;
  const StepRecord& r = (*replay_)[replayAt_++];
  const bool segment = kind != StepKind::Initial && kind != StepKind::ChainEnd;
  if (segment ? !r.isSegment() || r.node != node : r.kind != kind || r.node != node)
    throw InputError("the checkpoint does not match this run at record " + std::to_string(replayAt_ - 1) +
                     " (another front node or step kind): it was written for another input, options or engine version");
  return &r;
}

void Grower::logStep(StepKind kind, int node) {
  if (!log_) return;
  StepRecord r;
  r.kind = kind;
  r.node = node;
  log_->append(std::move(r));
}

void Grower::replay(const std::vector<StepRecord>& steps) {
  if (steps.empty()) return;
  if (started_) throw OptionsError("replay needs a grower that has not stepped yet");
  Observer* observer = observer_;
  observer_ = nullptr;
  replay_ = &steps;
  replayAt_ = 0;
  try {
    while (replayAt_ < steps.size())
      if (!step())
        throw InputError("the checkpoint does not match this run: the growth ended at record " +
                         std::to_string(replayAt_) + " of " + std::to_string(steps.size()) +
                         " (it was written for another input, options or engine version)");
  } catch (...) {
    observer_ = observer;
    replay_ = nullptr;
    throw;
  }
  observer_ = observer;
  replay_ = nullptr;
}

StopReason Grower::interruption(const RunLimits& limits, Observer* observer, double t0) {
  if ((limits.cancel && limits.cancel->load()) || (observer && observer->cancelRequested())) return StopReason::Cancelled;
  if (limits.timeLimitSeconds > 0 && now() - t0 >= limits.timeLimitSeconds) return StopReason::TimeLimit;
  return StopReason::Running;
}

void Grower::run(const RunLimits& limits) {
  const double t0 = now();
  stats_.stopReason = StopReason::Running;
  while (true) {
    if (const StopReason why = interruption(limits, observer_, t0); why != StopReason::Running) {
      stats_.stopReason = why;
      break;
    }
    if (limits.maxSteps > 0 && stats_.steps >= limits.maxSteps) {
      stats_.stopReason = StopReason::StepLimit;
      break;
    }
    if (!step()) {
      stats_.stopReason = StopReason::Done;
      // The local improvement, once, when the growth is done (not in symmetry mode, whose chain
      // of mirror nodes a deletion must not touch).
      if (options_.improveRounds > 0 && !improved_ && !options_.symmetric) {
        improved_ = true;
        if (const StopReason why = LocalImprovement::run(*this, limits, t0); why != StopReason::Running)
          stats_.stopReason = why;
        stats_.openHoles = interiorFrontNodes();
      }
      // Last, on the whole model (a limit that stopped the improvement leaves the kept state
      // whole): the triangle pairs that are one quad of P.
      if (options_.mergeTriangles && !merged_ && stats_.stopReason == StopReason::Done) {
        merged_ = true;
        stats_.trianglesMerged = TriangleMerge::run(*this);
      }
      break;
    }
  }
  if (observer_) {
    emitProgress(true);
    ProgressEvent e;
    e.step = stats_.steps;
    e.faces = Z_.livePanels();
    e.frontSize = Z_.frontSize();
    e.fixes = stats_.repairs;
    e.elapsed = stats_.seconds;
    observer_->finished(e, stopReasonName(stats_.stopReason));
  }
}

nlohmann::json RepairRecord::toJson() const {
  return {{"step", step},
          {"where", {where.x(), where.y(), where.z()}},
          {"radius", radius},
          {"level", level},
          {"panelsRemoved", panelsRemoved},
          {"kind", deadlockKindName(kind)}};
}

std::vector<int> Grower::mergedAcrossPlane() const {
  // model() lists the live panels in id order.
  std::vector<int> index(Z_.panelCount(), -1);
  int k = 0;
  for (int p = 0; p < Z_.panelCount(); ++p)
    if (Z_.panel(p).alive) index[p] = k++;
  std::vector<int> out;
  for (int p : acrossPlane_)
    if (p < (int)index.size() && index[p] >= 0) out.push_back(index[p]);
  std::sort(out.begin(), out.end());
  return out;
}

ZomeModel Grower::model() const {
  ZomeModel m;
  m.transform = transform_;
  std::vector<int> remap(Z_.nodeCount(), -1);
  for (int v = 0; v < Z_.nodeCount(); ++v)
    if (Z_.nodeAlive(v)) {
      remap[v] = (int)m.nodes.size();
      m.nodes.push_back(Z_.position(v));
    }
  nlohmann::json classes = nlohmann::json::array();
  for (int p = 0; p < Z_.panelCount(); ++p) {
    const FrontPanel& f = Z_.panel(p);
    if (!f.alive) continue;
    std::vector<int> face;
    for (int i = 0; i < f.n; ++i) face.push_back(remap[f.v[i]]);
    m.panels.push_back(face);
    classes.push_back(f.panelClass);
  }
  nlohmann::json reps = nlohmann::json::array();
  for (const RepairRecord& r : repairs_) reps.push_back(r.toJson());
  // No timings in the model: same input and options give a byte-identical file. The cache-miss
  // counts are work figures like the time (a resumed run starts with empty caches): report only.
  nlohmann::json stats = stats_.toJson();
  stats.erase("seconds");
  stats.erase("projections");
  stats.erase("costEvaluations");
  stats["improvement"].erase("seconds");
  m.extra["engine"] = {{"parameters", options_.toJson()}, {"stats", stats}, {"repairs", reps},
                       {"nodeOrder", "arrival"}};
  m.extra["panel_classes"] = classes;
  return m;
}

}  // namespace zome
