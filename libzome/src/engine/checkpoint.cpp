#include "zome/checkpoint.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "zome/error.hpp"
#include "zome/io/atomic_file.hpp"
#include "zome/rationalize.hpp"

namespace zome {

namespace {

constexpr const char* kFormat = "zome-checkpoint";
constexpr int kVersion = 2;  // 2: 14 prune reasons (PruneReason::Repeat)

struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) {
      h ^= c[i];
      h *= 1099511628211ull;
    }
  }
  template <class T>
  void value(const T& v) {
    bytes(&v, sizeof v);
  }
  std::string hex() const {
    char s[17];
    std::snprintf(s, sizeof s, "%016llx", (unsigned long long)h);
    return s;
  }
};

std::string checksumOf(const nlohmann::json& j) {
  Fnv f;
  const std::string text = j.dump();
  f.bytes(text.data(), text.size());
  return f.hex();
}

// A step as a compact array: [kind, node, candidates, [pruned...], flags, [[class, a,b, a,b, a,b, ...], ...]],
// flags = 1 (budget exhausted) | 2 (branching cut) | 4 (no valid first panel: a deadlock kind).
nlohmann::json stepJson(const StepRecord& r) {
  nlohmann::json j = nlohmann::json::array({(int)r.kind, r.node});
  if (!r.isSegment()) return j;
  j.push_back(r.candidates);
  j.push_back(r.pruned);
  j.push_back((r.budgetExhausted ? 1 : 0) | (r.branchingCut ? 2 : 0) | (r.noFirstPanel ? 4 : 0));
  nlohmann::json panels = nlohmann::json::array();
  for (const PlannedPanel& p : r.panels) {
    nlohmann::json q = nlohmann::json::array({p.panelClass});
    for (const GVec3& c : p.corners)
      for (const Golden& g : {c.x, c.y, c.z}) {
        q.push_back(g.a);
        q.push_back(g.b);
      }
    panels.push_back(std::move(q));
  }
  j.push_back(std::move(panels));
  return j;
}

StepRecord stepFrom(const nlohmann::json& j) {
  if (!j.is_array() || j.size() < 2) throw std::runtime_error("a step is not an array [kind, node, ...]");
  StepRecord r;
  const int kind = j[0].get<int>();
  if (kind < 0 || kind > (int)StepKind::GiveUp) throw std::runtime_error("unknown step kind " + std::to_string(kind));
  r.kind = (StepKind)kind;
  r.node = j[1].get<int>();
  if (!r.isSegment()) return r;
  if (j.size() != 6 || !j[3].is_array() || j[3].size() != kNumPruneReasons || !j[5].is_array())
    throw std::runtime_error("a segment step needs [kind, node, candidates, pruned, flags, panels]");
  r.candidates = j[2].get<long>();
  for (int i = 0; i < kNumPruneReasons; ++i) r.pruned[i] = j[3][i].get<long>();
  const int flags = j[4].get<int>();
  if (flags < 0 || flags > 7) throw std::runtime_error("unknown step flags " + std::to_string(flags));
  r.budgetExhausted = (flags & 1) != 0;
  r.branchingCut = (flags & 2) != 0;
  r.noFirstPanel = (flags & 4) != 0;
  for (const nlohmann::json& q : j[5]) {
    if (!q.is_array() || q.size() < 1 + 3 * 6 || (q.size() - 1) % 6 != 0)
      throw std::runtime_error("a panel is not [class, 3 or 4 corners of 6 integers]");
    PlannedPanel p;
    p.panelClass = q[0].get<int>();
    for (size_t i = 1; i < q.size(); i += 6)
      p.corners.push_back({{q[i].get<int64_t>(), q[i + 1].get<int64_t>()},
                           {q[i + 2].get<int64_t>(), q[i + 3].get<int64_t>()},
                           {q[i + 4].get<int64_t>(), q[i + 5].get<int64_t>()}});
    if (p.corners.size() > 4) throw std::runtime_error("a panel has more than 4 corners");
    r.panels.push_back(std::move(p));
  }
  if ((r.kind == StepKind::Fill) != !r.panels.empty())
    throw std::runtime_error("a fill step without panels, or panels on a step that filled nothing");
  return r;
}

std::string shortValue(const nlohmann::json& v) {
  if (v.is_null()) return "not given";
  if (v.is_number_float()) {  // 40, not 40.0
    const double d = v.get<double>();
    if (std::isfinite(d) && d == std::floor(d) && std::fabs(d) < 1e15) return std::to_string((long long)d);
  }
  std::string s = v.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

}  // namespace

void CheckpointOptions::validate() const {
  if (!(intervalSeconds > 0) || !std::isfinite(intervalSeconds))
    throw OptionsError("checkpoint.intervalSeconds = " + std::to_string(intervalSeconds) +
                       " is out of range (seconds between checkpoint saves, > 0)");
}

void StepLog::append(StepRecord r) {
  std::lock_guard<std::mutex> lock(mutex_);
  steps_.push_back(std::move(r));
}

std::vector<StepRecord> StepLog::copy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return steps_;
}

size_t StepLog::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return steps_.size();
}

std::string fileFingerprint(const std::string& path) {
  const std::string bytes = io::readFile(path);
  Fnv f;
  f.bytes(bytes.data(), bytes.size());
  return "fnv1a64:" + f.hex() + ":" + std::to_string(bytes.size());
}

std::string meshFingerprint(const TriMesh& mesh) {
  Fnv f;
  f.value((std::uint64_t)mesh.n_vertices());
  f.value((std::uint64_t)mesh.n_faces());
  for (auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    for (int i = 0; i < 3; ++i) {
      const double c = p[i] == 0 ? 0.0 : p[i];  // −0 = +0
      f.value(c);
    }
  }
  for (auto fh : mesh.faces())
    for (auto v : mesh.fv_range(fh)) f.value((std::int64_t)v.idx());
  return "fnv1a64:" + f.hex();
}

nlohmann::json checkpointOptionsJson(const RationalizeOptions& o) {
  nlohmann::json j = o.toJson();
  j.erase("timeLimitSeconds");  // a limit only says when to stop, not what grows
  j["allowRemesh"] = o.allowRemesh;
  nlohmann::json g = o.grow.toJson();
  g.erase("b0World");  // the Session derives both from the scale request and the seed
  g.erase("start");
  for (auto it = g.begin(); it != g.end(); ++it) j["grow." + it.key()] = it.value();
  nlohmann::json rot = nlohmann::json::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rot.push_back(o.grow.rotation(r, c));
  j["grow.rotation"] = rot;
  nlohmann::json s = {{"enabled", o.symmetry.enabled}, {"planeType", o.symmetry.planeType},
                      {"maxResidual", o.symmetry.maxResidual}};
  if (o.symmetry.plane)
    s["plane"] = {o.symmetry.plane->point.x(),  o.symmetry.plane->point.y(),  o.symmetry.plane->point.z(),
                  o.symmetry.plane->normal.x(), o.symmetry.plane->normal.y(), o.symmetry.plane->normal.z()};
  j["symmetry"] = s;
  return j;
}

std::string Checkpoint::serialize() const {
  nlohmann::json j = {{"format", kFormat}, {"version", kVersion}};
  j["identity"] = {{"input", inputIdentity}, {"surface", surface}, {"options", options}};
  nlohmann::json ts = nlohmann::json::array();
  for (const auto& log : tries) {
    nlohmann::json steps = nlohmann::json::array();
    for (const StepRecord& r : log) steps.push_back(stepJson(r));
    ts.push_back({{"steps", std::move(steps)}});
  }
  j["tries"] = std::move(ts);
  j["checksum"] = checksumOf(j);
  return j.dump() + "\n";
}

Checkpoint Checkpoint::parse(const std::string& text, const std::string& name) {
  auto damaged = [&](const std::string& why) {
    return InputError("checkpoint " + name + " is damaged (" + why + "); delete it and start the run afresh");
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception&) {
    throw damaged("not JSON: truncated or overwritten?");
  }
  if (!j.is_object() || !j.contains("format") || j["format"] != kFormat)
    throw InputError("checkpoint " + name + " is not a zome checkpoint (no \"format\": \"zome-checkpoint\")");
  if (!j.contains("version") || j["version"] != kVersion)
    throw InputError("checkpoint " + name + " has format version " + shortValue(j.value("version", nlohmann::json())) +
                     "; this program reads version " + std::to_string(kVersion));
  if (!j.contains("checksum") || !j["checksum"].is_string()) throw damaged("no checksum");
  const std::string sum = j["checksum"].get<std::string>();
  j.erase("checksum");
  if (checksumOf(j) != sum) throw damaged("checksum mismatch: the file was changed after it was written");
  Checkpoint c;
  try {
    const nlohmann::json& id = j.at("identity");
    c.inputIdentity = id.at("input").get<std::string>();
    c.surface = id.at("surface").get<std::string>();
    c.options = id.at("options");
    for (const nlohmann::json& t : j.at("tries")) {
      std::vector<StepRecord> log;
      for (const nlohmann::json& s : t.at("steps")) log.push_back(stepFrom(s));
      c.tries.push_back(std::move(log));
    }
  } catch (const std::exception& e) {
    throw damaged(e.what());
  }
  return c;
}

Checkpoint Checkpoint::read(const std::string& path) { return parse(io::readFile(path), path); }

void Checkpoint::requireSameRun(const std::string& input, const std::string& surf, const nlohmann::json& opts,
                                const std::string& name) const {
  if (input != inputIdentity)
    throw InputError("checkpoint " + name + " was written for another input file (" + inputIdentity + ", now " +
                     input + ")");
  for (auto it = opts.begin(); it != opts.end(); ++it)
    if (!options.contains(it.key()) || options[it.key()] != it.value())
      throw InputError("checkpoint " + name + " was written with other options: " + it.key() + " " +
                       shortValue(options.value(it.key(), nlohmann::json())) + " there, " + shortValue(it.value()) +
                       " now");
  for (auto it = options.begin(); it != options.end(); ++it)
    if (!opts.contains(it.key()))
      throw InputError("checkpoint " + name + " was written with other options: " + it.key() + " " +
                       shortValue(it.value()) + " there, not given now");
  if (surf != surface)
    throw InputError("checkpoint " + name + " was written for another surface (the input after the repairs differs: "
                     "other repair flags?)");
}

}  // namespace zome
