#pragma once
// The input-repair flags shared by `zome inspect` and `zome rationalize` (--cut, --cut-plane,
// --cut-vertex, --component, --no-fill-holes, --strict), parsed into zome::PrepareOptions.
#include <string>
#include <vector>

#include "cli.hpp"
#include "zome/input_repair.hpp"

namespace zome::cli {

/// The flags, for an Args spec list.
std::vector<OptionSpec> repairOptionSpecs();
/// The options they give. @throws OptionsError naming the flag for a malformed value.
PrepareOptions repairOptions(const Args& args);
/// Prints each repair step on its own line ("input: <step>") to `out`.
void printRepairSteps(const PreparedSurface& prepared, std::ostream& out);

}  // namespace zome::cli
