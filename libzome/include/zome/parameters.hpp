#pragma once
/// @file parameters.hpp
/// The one table of engine parameters: for each numeric parameter of GrowOptions and each
/// run-level one of RationalizeOptions, its name, kind, range, default, unit, one-line help and
/// member access. GrowOptions::set / validate / toJson, RationalizeOptions::validate, the report's
/// "parameters", the CLI's flags, help and range checks, and the studio's spin boxes and slot
/// descriptions all read it, so a parameter has one name, one default and one range everywhere.
///
/// Defaults are not written here: a parameter's default is the in-class initializer of its
/// member (read from a default-constructed struct), so it exists once.
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace zome {

struct GrowOptions;
struct RationalizeOptions;

enum class ParameterKind { Int, Double, Bool };
/// Where the member lives: GrowOptions (engine) or RationalizeOptions (run: scale, tries, limits).
enum class ParameterScope { Grow, Run };

class Parameter {
public:
  const char* name;       ///< the member's name, e.g. "maxNodeDistance" (also the key in JSON and `--set`)
  ParameterKind kind;
  ParameterScope scope;
  double min, max;        ///< allowed range (max may be +inf)
  bool minExclusive;      ///< true: value > min (e.g. a length), false: value >= min
  /// Non-null when 0 is allowed outside the range with a special meaning ("no limit", "not given").
  const char* zeroMeans;
  const char* unit;       ///< "b0", "degrees", "seconds", "panels", "" ...
  const char* help;       ///< one line, without the default or the range
  const char* cliFlag;    ///< dedicated `zome rationalize` flag ("--alpha"), or nullptr (then only `--set`)
  /// Written in the report's and the model's "parameters" (false for what never changes the model,
  /// e.g. threads, or for what is written otherwise).
  bool inJson;

  /// The default: the member of a default-constructed GrowOptions / RationalizeOptions.
  double defaultValue() const;
  double get(const RationalizeOptions& o) const;
  /// Checks then sets. @throws OptionsError naming `name`, the value and the range.
  void set(RationalizeOptions& o, double value) const;
  /// Grow-scope parameters only (ZOME_ASSERT otherwise).
  double get(const GrowOptions& o) const;
  void set(GrowOptions& o, double value) const;
  /// The member's value as JSON, in the member's own C++ type (so files keep their number format).
  nlohmann::json json(const RationalizeOptions& o) const;
  nlohmann::json json(const GrowOptions& o) const;

  /// Throws OptionsError unless `value` has this kind and lies in the range (or is 0 where zeroMeans
  /// allows it and `allowZero`). `label` names it in the message (default: the name).
  void check(double value, const std::string& label = "", bool allowZero = true) const;
  bool accepts(double value, bool allowZero = true) const;
  /// "0..1", "(0, 180]", ">= 1", "1..8" — for messages and help.
  std::string rangeText() const;
  /// One line for `--help`, a tooltip or a slot description: help, range, unit, default.
  std::string describe() const;

  // Member access, generated in parameters.cpp (one line per parameter).
  double (*getGrow_)(const GrowOptions&);
  void (*setGrow_)(GrowOptions&, double);
  nlohmann::json (*jsonGrow_)(const GrowOptions&);
  double (*getRun_)(const RationalizeOptions&);
  void (*setRun_)(RationalizeOptions&, double);
  nlohmann::json (*jsonRun_)(const RationalizeOptions&);
};

/// Every parameter, engine ones (GrowOptions order) first, then the run-level ones.
const std::vector<Parameter>& parameters();
/// The parameter called `name`, or nullptr.
const Parameter* findParameter(const std::string& name);
/// The parameter called `name`. @throws OptionsError listing the known names.
const Parameter& parameter(const std::string& name);
/// Names of all parameters, comma separated (for error messages and help).
std::string parameterNames(ParameterScope scope);

/// Sets any parameter of the table by name (GrowOptions ones in o.grow). @throws OptionsError.
void setParameter(RationalizeOptions& o, const std::string& name, double value);
double getParameter(const RationalizeOptions& o, const std::string& name);

/// The items of a "NAME=VALUE,NAME=VALUE,..." list (`zome rationalize --set`, `zome_bench --set`),
/// in order; the names are not looked up here. @throws OptionsError naming a malformed item or
/// a value that is not a whole finite number.
std::vector<std::pair<std::string, double>> parseSettings(const std::string& list);

}  // namespace zome
