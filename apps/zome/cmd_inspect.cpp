// zome inspect INPUT [--json] [repair flags]: the topology and defects of a surface file, and
// whether (after which repairs) `zome rationalize` can grow on it.
#include "zome/openmesh_gcc_warning.hpp"  // first: silences a GCC 12 false positive in OpenMesh
#include <iostream>

#include "cli.hpp"
#include "repair_options.hpp"
#include "zome/error.hpp"
#include "zome/inspect.hpp"
#include "zome/mesh_io.hpp"

namespace zome::cli {

int runInspect(int argc, char** argv) {
  std::vector<OptionSpec> specs{{"--json", "", "print the report as JSON instead of text (default: text)"}};
  for (auto& s : repairOptionSpecs()) specs.push_back(s);
  Args args(argc, argv,
            "zome inspect INPUT [--json] [--cut auto | --cut-plane P,N | --cut-vertex I] [--component K]\n"
            "                   [--no-fill-holes] [--strict]\n\n"
            "Reads a surface (.obj, .off, .ply, .stl; ascii or binary PLY/STL) and reports vertices, faces,\n"
            "components, boundary loops, Euler characteristic, genus, area, bounds, and every defect found in\n"
            "the raw polygons (non-manifold edges/vertices, degenerate or duplicate faces, NaN/inf coordinates,\n"
            "isolated vertices, inconsistent orientation), whether it is a disk as it is, and which repairs\n"
            "'zome rationalize' with the same repair flags would make (docs/robustness.md).\n"
            "Exit 0 when rationalize can use it (as it is or after the repairs listed), 3 when it cannot\n"
            "(after printing the report) or the file cannot be read.",
            specs, 1, 1);
  if (args.done()) return kOk;
  if (!args.ok()) return kUsage;
  const PrepareOptions options = repairOptions(args);
  const PolygonSoup soup = readPolygonSoup(args.positional()[0]);
  const MeshReport report = inspectPolygons(soup);
  std::string problem;
  PreparedSurface prepared;
  try {
    prepared = prepareSurface(soup, options);
  } catch (const InputError& e) {
    problem = e.what();
    const std::string prefix = soup.file + ": ";
    if (problem.rfind(prefix, 0) == 0) problem = problem.substr(prefix.size());
  }
  if (args.has("--json")) {
    nlohmann::json j = report.toJson();
    j["usable"] = problem.empty();
    j["preparation"] = problem.empty() ? prepared.toJson() : nlohmann::json{{"problem", problem}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << report.toText();
    if (!problem.empty()) std::cout << "usable for rationalize: no: " << problem << "\n";
    else if (prepared.unchanged()) std::cout << "usable for rationalize: yes, as it is\n";
    else {
      std::cout << "usable for rationalize: yes, after " << prepared.steps.size() << " repair"
                << (prepared.steps.size() == 1 ? "" : "s") << ":\n";
      for (const std::string& s : prepared.steps) std::cout << "  - " << s << "\n";
    }
  }
  return problem.empty() ? kOk : kInput;
}

}  // namespace zome::cli
