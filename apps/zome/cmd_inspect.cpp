// zome inspect INPUT [--json]: the topology and defects of a surface file.
#include <iostream>

#include "cli.hpp"
#include "zome/inspect.hpp"

namespace zome::cli {

int runInspect(int argc, char** argv) {
  Args args(argc, argv,
            "zome inspect INPUT [--json]\n\n"
            "Reads a surface (.obj, .off, .ply, .stl; ascii or binary PLY/STL) and reports vertices, faces,\n"
            "components, boundary loops, Euler characteristic, genus, area, bounds, and every defect found in\n"
            "the raw polygons (non-manifold edges/vertices, degenerate or duplicate faces, NaN/inf coordinates,\n"
            "isolated vertices, inconsistent orientation), and whether it is a usable disk for 'zome rationalize'.\n"
            "Exit 0 when the surface is usable, 3 when it is not (after printing the report) or cannot be read.",
            {{"--json", "", "print the report as JSON instead of text (default: text)"}}, 1, 1);
  if (args.done()) return kOk;
  if (!args.ok()) return kUsage;
  const MeshReport report = inspectSurface(args.positional()[0]);
  if (args.has("--json")) std::cout << report.toJson().dump(2) << "\n";
  else std::cout << report.toText();
  return report.diskProblem().empty() ? kOk : kInput;
}

}  // namespace zome::cli
