// The native model format .zome.json (docs/format.md): writing is deterministic, reading strict.
#include "zome/io/model_json.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <sstream>

#include <Eigen/LU>

#include "zome/error.hpp"
#include "zome/io/atomic_file.hpp"

namespace zome::io {
namespace {

using nlohmann::json;

const char* const kReserved[] = {"format", "version", "transform", "nodes", "panels"};
constexpr double kRotationTolerance = 1e-6;

bool isReserved(const std::string& key) {
  for (const char* r : kReserved)
    if (key == r) return true;
  return false;
}

std::string describe(const json& v) {
  std::string text = v.dump(-1, ' ', false, json::error_handler_t::replace);
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return std::string(v.type_name()) + " " + text;
}

/// Structural problem of a model in memory, "" if none: the same rules the reader enforces, so a
/// written file always reads back.
std::string structuralProblem(const ZomeModel& m) {
  const Transform& t = m.transform;
  if (!std::isfinite(t.scale) || !(t.scale > 0)) return "transform.scale must be finite and positive";
  if (!t.rotation.allFinite() || !t.translation.allFinite()) return "transform holds a non-finite number";
  const double orth = (t.rotation.transpose() * t.rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orth > kRotationTolerance) return "transform.rotation is not orthonormal";
  if (std::abs(t.rotation.determinant() - 1.0) > kRotationTolerance) return "transform.rotation is not a proper rotation";
  if (m.nodes.size() > (size_t)std::numeric_limits<int>::max()) return "too many nodes";
  for (size_t p = 0; p < m.panels.size(); ++p) {
    const auto& panel = m.panels[p];
    if (panel.size() != 3 && panel.size() != 4) return "panels[" + std::to_string(p) + "] has " + std::to_string(panel.size()) + " corners";
    for (size_t k = 0; k < panel.size(); ++k) {
      if (panel[k] < 0 || (size_t)panel[k] >= m.nodes.size())
        return "panels[" + std::to_string(p) + "][" + std::to_string(k) + "]: index out of range";
      for (size_t l = 0; l < k; ++l)
        if (panel[l] == panel[k]) return "panels[" + std::to_string(p) + "] repeats node " + std::to_string(panel[k]);
    }
  }
  if (!m.extra.is_object()) return "extra must be a JSON object";
  for (const auto& item : m.extra.items())
    if (isReserved(item.key())) return "extra holds the reserved key '" + item.key() + "'";
  return "";
}

void checkWritable(const ZomeModel& m) {
  const std::string problem = structuralProblem(m);
  if (!problem.empty()) throw Error("cannot write model: " + problem);
}

std::string number(double v) { return json(v).dump(); }

std::string vec3(const Eigen::Vector3d& v) { return "[" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + "]"; }

/// Strict reader: every check names the source and the field.
class Reader {
public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw InputError(source_ + ": " + field + ": " + problem);
  }

  const json& member(const json& obj, const std::string& key, const std::string& path) const {
    auto it = obj.find(key);
    if (it == obj.end()) fail(path.empty() ? key : path + "." + key, "missing");
    return *it;
  }

  void expectObject(const json& v, const std::string& path) const {
    if (!v.is_object()) fail(path, "expected an object, got " + describe(v));
  }

  void expectArray(const json& v, const std::string& path, size_t minSize, size_t maxSize) const {
    if (!v.is_array()) fail(path, "expected an array, got " + describe(v));
    if (v.size() < minSize || v.size() > maxSize) {
      const std::string want = minSize == maxSize ? std::to_string(minSize) : std::to_string(minSize) + " or " + std::to_string(maxSize);
      fail(path, "expected " + want + " entries, got " + std::to_string(v.size()));
    }
  }

  int64_t integer(const json& v, const std::string& path) const {
    if (v.is_number_unsigned()) {
      const uint64_t u = v.get<uint64_t>();
      if (u > (uint64_t)std::numeric_limits<int64_t>::max()) fail(path, "integer " + v.dump() + " is out of the 64-bit range");
      return (int64_t)u;
    }
    if (v.is_number_integer()) return v.get<int64_t>();
    if (v.is_number_float()) {
      const double d = v.get<double>();
      if (std::isfinite(d) && d == std::floor(d) && std::abs(d) >= 9.2e18)
        fail(path, "integer " + v.dump() + " is out of the 64-bit range");
      fail(path, "expected an integer, got " + v.dump());
    }
    fail(path, "expected an integer, got " + describe(v));
  }

  double real(const json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, "expected a number, got " + describe(v));
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(path, "number is not finite");
    return d;
  }

  Eigen::Vector3d vector3(const json& v, const std::string& path) const {
    expectArray(v, path, 3, 3);
    return {real(v[0], path + "[0]"), real(v[1], path + "[1]"), real(v[2], path + "[2]")};
  }

private:
  std::string source_;
};

}  // namespace

json modelToJson(const ZomeModel& model) {
  checkWritable(model);
  json j = json::object();
  j["format"] = kModelFormat;
  j["version"] = kModelVersion;
  const Transform& t = model.transform;
  json rotation = json::array();
  for (int r = 0; r < 3; ++r) rotation.push_back({t.rotation(r, 0), t.rotation(r, 1), t.rotation(r, 2)});
  j["transform"] = {{"scale", t.scale},
                    {"rotation", rotation},
                    {"translation", {t.translation.x(), t.translation.y(), t.translation.z()}}};
  json nodes = json::array();
  for (const GVec3& n : model.nodes) nodes.push_back(n.coefficients());
  j["nodes"] = std::move(nodes);
  json panels = json::array();
  for (const auto& p : model.panels) panels.push_back(p);
  j["panels"] = std::move(panels);
  for (const auto& item : model.extra.items()) j[item.key()] = item.value();
  return j;
}

std::string modelToText(const ZomeModel& model) {
  checkWritable(model);
  std::ostringstream s;
  const Transform& t = model.transform;
  s << "{\n";
  s << "  \"format\": \"" << kModelFormat << "\",\n";
  s << "  \"version\": " << kModelVersion << ",\n";
  s << "  \"transform\": {\n";
  s << "    \"scale\": " << number(t.scale) << ",\n";
  s << "    \"rotation\": [" << vec3(t.rotation.row(0).transpose()) << ", " << vec3(t.rotation.row(1).transpose()) << ", "
    << vec3(t.rotation.row(2).transpose()) << "],\n";
  s << "    \"translation\": " << vec3(t.translation) << "\n";
  s << "  },\n";
  s << "  \"nodes\": [";
  for (size_t i = 0; i < model.nodes.size(); ++i) {
    const auto c = model.nodes[i].coefficients();
    s << (i ? ",\n    [" : "\n    [");
    for (int k = 0; k < 6; ++k) s << (k ? ", " : "") << c[k];
    s << "]";
  }
  s << (model.nodes.empty() ? "],\n" : "\n  ],\n");
  s << "  \"panels\": [";
  for (size_t i = 0; i < model.panels.size(); ++i) {
    s << (i ? ",\n    [" : "\n    [");
    for (size_t k = 0; k < model.panels[i].size(); ++k) s << (k ? ", " : "") << model.panels[i][k];
    s << "]";
  }
  s << (model.panels.empty() ? "]" : "\n  ]");
  // Further keys in name order (nlohmann's object is sorted), each pretty-printed and indented.
  for (const auto& item : model.extra.items()) {
    std::string value = item.value().dump(2, ' ', false, json::error_handler_t::replace);
    std::string indented;
    for (char c : value) {
      indented += c;
      if (c == '\n') indented += "  ";
    }
    s << ",\n  " << json(item.key()).dump(-1, ' ', false, json::error_handler_t::replace) << ": " << indented;
  }
  s << "\n}\n";
  return s.str();
}

ZomeModel modelFromJson(const json& j, const std::string& source) {
  const Reader in(source);
  in.expectObject(j, "(top level)");
  ZomeModel m;

  const json& format = in.member(j, "format", "");
  if (!format.is_string()) in.fail("format", "expected the string \"zome-mesh\", got " + describe(format));
  if (format.get<std::string>() != kModelFormat)
    in.fail("format", "expected \"zome-mesh\", got " + format.dump(-1, ' ', false, json::error_handler_t::replace));
  const int64_t version = in.integer(in.member(j, "version", ""), "version");
  if (version > kModelVersion)
    in.fail("version", std::to_string(version) + " is newer than this program reads (" + std::to_string(kModelVersion) + ")");
  if (version < 1) in.fail("version", "must be 1, got " + std::to_string(version));

  const json& transform = in.member(j, "transform", "");
  in.expectObject(transform, "transform");
  for (const auto& item : transform.items())
    if (item.key() != "scale" && item.key() != "rotation" && item.key() != "translation")
      in.fail("transform." + item.key(), "unknown key (expected scale, rotation, translation)");
  m.transform.scale = in.real(in.member(transform, "scale", "transform"), "transform.scale");
  if (!(m.transform.scale > 0)) in.fail("transform.scale", "must be positive, got " + number(m.transform.scale));
  const json& rotation = in.member(transform, "rotation", "transform");
  in.expectArray(rotation, "transform.rotation", 3, 3);
  for (int r = 0; r < 3; ++r)
    m.transform.rotation.row(r) = in.vector3(rotation[(size_t)r], "transform.rotation[" + std::to_string(r) + "]").transpose();
  const Eigen::Matrix3d& R = m.transform.rotation;
  const double orth = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orth > kRotationTolerance)
    in.fail("transform.rotation", "not orthonormal (|RᵀR − I| = " + number(orth) + " > 1e-6)");
  if (std::abs(R.determinant() - 1.0) > kRotationTolerance)
    in.fail("transform.rotation", "not a proper rotation (determinant " + number(R.determinant()) + ", a reflection?)");
  m.transform.translation = in.vector3(in.member(transform, "translation", "transform"), "transform.translation");

  const json& nodes = in.member(j, "nodes", "");
  in.expectArray(nodes, "nodes", 0, (size_t)std::numeric_limits<int>::max());
  m.nodes.reserve(nodes.size());
  for (size_t i = 0; i < nodes.size(); ++i) {
    const std::string path = "nodes[" + std::to_string(i) + "]";
    in.expectArray(nodes[i], path, 6, 6);
    std::array<int64_t, 6> c;
    for (size_t k = 0; k < 6; ++k) c[k] = in.integer(nodes[i][k], path + "[" + std::to_string(k) + "]");
    m.nodes.push_back(GVec3::fromCoefficients(c));
  }

  const json& panels = in.member(j, "panels", "");
  in.expectArray(panels, "panels", 0, std::numeric_limits<size_t>::max());
  m.panels.reserve(panels.size());
  for (size_t p = 0; p < panels.size(); ++p) {
    const std::string path = "panels[" + std::to_string(p) + "]";
    in.expectArray(panels[p], path, 3, 4);
    std::vector<int> panel;
    for (size_t k = 0; k < panels[p].size(); ++k) {
      const std::string field = path + "[" + std::to_string(k) + "]";
      const int64_t index = in.integer(panels[p][k], field);
      if (index < 0 || (uint64_t)index >= m.nodes.size())
        in.fail(field, "index " + std::to_string(index) + " out of range (" + std::to_string(m.nodes.size()) + " nodes)");
      for (size_t l = 0; l < k; ++l)
        if (panel[l] == index) in.fail(field, "node " + std::to_string(index) + " appears twice in the panel");
      panel.push_back((int)index);
    }
    m.panels.push_back(std::move(panel));
  }

  for (const auto& item : j.items())
    if (!isReserved(item.key())) m.extra[item.key()] = item.value();
  return m;
}

ZomeModel modelFromText(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    // parse_error for bad syntax, out_of_range for numbers like 1e400 that overflow a double.
    std::string what = e.what();
    const size_t colon = what.find("] ");  // drop nlohmann's "[json.exception.parse_error.101] " prefix
    if (colon != std::string::npos) what = what.substr(colon + 2);
    throw InputError(source + ": not valid JSON: " + what);
  }
  return modelFromJson(j, source);
}

void writeModel(const ZomeModel& model, const std::string& path) { writeFileAtomically(path, modelToText(model)); }

ZomeModel readModel(const std::string& path) { return modelFromText(readFile(path), path); }

}  // namespace zome::io
