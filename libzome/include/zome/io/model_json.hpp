#pragma once
/// @file model_json.hpp
/// The native model format `.zome.json` (specified in docs/format.md):
/// `{"format":"zome-mesh","version":1,"transform":{...},"nodes":[[ax,bx,ay,by,az,bz],...],
///   "panels":[[i,j,k],[i,j,k,l],...], ...further keys = ZomeModel::extra}`.
/// Reading is strict: every field is checked for type, integer-ness, range and shape, and the
/// first problem is thrown as InputError "<source>: <field>: <problem>". Geometric validity
/// (struts, planarity, convexity) is the validator's job, not this layer's.
#include <string>

#include <nlohmann/json.hpp>

#include "zome/model.hpp"

namespace zome::io {

/// Format name and the newest version this library reads and writes.
inline constexpr const char* kModelFormat = "zome-mesh";
inline constexpr int kModelVersion = 1;

/// The model as a JSON object. @throws Error if model.extra is not an object or holds a reserved
/// key ("format", "version", "transform", "nodes", "panels").
nlohmann::json modelToJson(const ZomeModel& model);

/// The file text: deterministic (same model → byte-identical text), one node or panel per line,
/// further keys sorted by name. Doubles are written in the shortest form that reads back exactly.
std::string modelToText(const ZomeModel& model);

/// Strict reading. @param source names the file in error messages.
/// @throws InputError "<source>: <field>: <problem>", e.g. "m.zome.json: panels[3][1]: index 17
///   out of range (12 nodes)".
ZomeModel modelFromJson(const nlohmann::json& j, const std::string& source);

/// Parses JSON text and reads it strictly. @throws InputError "<source>: ..." (also for bad JSON).
ZomeModel modelFromText(const std::string& text, const std::string& source);

/// Writes modelToText() via writeFileAtomically. @throws Error naming the path.
void writeModel(const ZomeModel& model, const std::string& path);

/// Reads and checks a model file. @throws InputError "<path>: ...".
ZomeModel readModel(const std::string& path);

}  // namespace zome::io
