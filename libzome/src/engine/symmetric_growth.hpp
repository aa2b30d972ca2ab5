#pragma once
// Symmetry mode inside the grower (private to the engine; see zome/symmetry.hpp and
// docs/symmetry.md): the initial strut in the mirror plane, the growth of the chain of symmetry
// nodes at its two outer ends, and the rules that keep the half model on its side.
#include <vector>

#include "zome/front.hpp"
#include "zome/grower.hpp"

namespace zome {

class SymmetricGrowth {
public:
  /// A symmetry node with exactly one front neighbour on the mirror plane: one of the two ends of
  /// the chain, the only symmetry nodes that may be queued.
  static bool isChainEnd(const FrontMesh& Z, int v);
  /// The chain of symmetry nodes in front order (empty before the first panel).
  static std::vector<int> chain(const FrontMesh& Z);
  /// First panel: on the best in-plane strut at the start (the lattice origin), on the x > 0 side.
  static void placeInitialPanel(Grower& g);
  /// Popped chain end e: the best in-plane strut e → t with the fill that covers e in the half
  /// space, or e is finished when no strut and fill fit.
  static void growChainEnd(Grower& g, int e);
  /// A repair around `segment` could reach panels on the chain (they must stay: a hole in the
  /// chain would leave a hole between the two halves).
  static bool repairMayTouchChain(const Grower& g, const std::vector<int>& segment);

private:
  static void reportChain(Grower& g);
};

}  // namespace zome
