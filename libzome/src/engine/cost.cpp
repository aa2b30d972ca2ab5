// The parts of cost.hpp that check options: they live in the engine stage because the ranges of
// alpha and the sample density are the engine parameters' (zome/parameters.hpp), stated once.
#include "zome/cost.hpp"

#include <cmath>
#include <string>

#include "zome/error.hpp"
#include "zome/parameters.hpp"

namespace zome {

void CostOptions::validate() const {
  parameter("alpha").check(alpha, "cost option alpha", false);
  parameter("costSamples").check(samplesPerEdge, "cost option samplesPerEdge", false);
}

double panelCost(const SurfaceQuery& surface, const std::vector<Eigen::Vector3d>& corners, double b0World,
                 const CostOptions& options) {
  if (!(b0World > 0) || !std::isfinite(b0World))
    throw OptionsError("panel cost: b0World = " + std::to_string(b0World) + " is invalid (a positive length)");
  options.validate();
  PanelEnergy energy(panelNormal(corners), b0World, options.alpha);
  for (const Eigen::Vector3d& x : panelSamples(corners, options.samplesPerEdge)) {
    const SurfacePoint p = surface.project(x);
    energy.add(x, p.point, p.normal);
  }
  return energy.value();
}

}  // namespace zome
