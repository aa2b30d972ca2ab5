#pragma once
// A growth on a plane disk that deadlocks and repairs: no distance bound and no rim rule (so a
// failed fill is never "where the model ends"), and a narrow search (so fills fail). Which narrowing deadlocks away from the rim is found by trying
// a short fixed list (deterministic); shared by the trace and the inspector widget tests.
#include <memory>

#include "analytic_surfaces.hpp"
#include "zome/grower.hpp"

namespace zome::test {

struct RepairingGrowth {
  PlaneDisk disk{4.0};
  std::unique_ptr<Grower> grower;
};

/// Grows (at most 300 steps) with `observer` under the first setting that repairs; the grower of
/// the last setting tried is returned either way (check stats().repairs).
template <class MakeObserver>
void growWithRepairs(RepairingGrowth& out, MakeObserver&& makeObserver) {
  struct Setting {
    int depth, branching;
  };
  for (const Setting s : {Setting{4, 2}, Setting{5, 1}, Setting{4, 1}, Setting{5, 2}}) {
    GrowOptions o;
    o.b0World = 1.0;
    o.maxDepth = s.depth;
    o.maxBranching = s.branching;
    o.maxNodeDistance = 100;
    o.rimOverhang = 100;
    o.maxRepairs = 12;
    out.grower = std::make_unique<Grower>(out.disk, o, makeObserver());
    RunLimits limits;
    limits.maxSteps = 300;
    out.grower->run(limits);
    if (out.grower->stats().repairs > 0) return;
  }
}

}  // namespace zome::test
