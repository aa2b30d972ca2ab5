#include "zome/openmesh_gcc_warning.hpp"  // first: silences a GCC 12 false positive in OpenMesh
#include "zome/prepare_input.hpp"

#include <string>

#include "zome/error.hpp"
#include "zome/rationalize.hpp"

namespace zome {

PreparedInput prepareInput(const PolygonSoup& soup, const PrepareOptions& repair) {
  PreparedInput in;
  in.prepared = prepareSurface(soup, repair);
  in.inputPoints = soup.points;
  // Holes filled before a cut have no patch in the final mesh (the cut renumbers the faces).
  for (size_t k = 0; k < in.prepared.holes.size(); ++k)
    if (!in.prepared.holes[k].beforeCut && !in.prepared.holes[k].patch.empty()) {
      in.filledHoles.push_back(in.prepared.holes[k].patch);
      in.holeIndex.push_back(k);
    }
  return in;
}

Eigen::Vector3d PreparedInput::inputPoint(long i, const char* label) const {
  if (i < 0 || i >= (long)inputPoints.size())
    throw OptionsError(std::string(label) + " " + std::to_string(i) + " is out of range (the file has " +
                       std::to_string(inputPoints.size()) + " vertices)");
  const Eigen::Vector3d& p = inputPoints[(size_t)i];
  if (!p.allFinite()) throw OptionsError(std::string(label) + ": that vertex has a non-finite coordinate");
  return p;
}

void PreparedInput::adapt(RationalizeOptions& o, const char* seedLabel) const {
  if (o.seedVertex && !unchanged()) {
    o.seedPoint = inputPoint(*o.seedVertex, seedLabel);
    o.seedVertex.reset();
  }
  o.filledHoles = filledHoles;
}

void PreparedInput::addToReport(nlohmann::json& report) const {
  nlohmann::json& input = report["input"];
  input = prepared.toJson();
  for (size_t k = 0; k < prepared.holes.size(); ++k) input["holes_filled"][k]["larger_than_a_panel"] = false;
  if (!report.contains("holes")) return;
  // What was done with each hole filled inside the rim (left open, or covered and why).
  for (const auto& h : report["holes"]["holes"]) {
    const size_t j = h["hole"].get<size_t>();
    if (j >= holeIndex.size()) continue;  // (not one of ours: adapt() sets every filled hole)
    auto& entry = input["holes_filled"][holeIndex[j]];
    entry["larger_than_a_panel"] = h["larger_than_a_panel"];
    entry["opened"] = h["opened"];
    entry["what"] = h["what"];
  }
}

}  // namespace zome
