#include "zome/cost.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "zome/angles.hpp"
#include "zome/error.hpp"

namespace zome {

namespace {

// Calls f(x) for every regular sample of the panel, without allocating:
//   triangle: the barycentric grid (i/k, j/k, (k−i−j)/k), i + j <= k: (k+1)(k+2)/2 points;
//   quad: the bilinear grid ((1−s)(1−t)c0 + s(1−t)c1 + s t c2 + (1−s) t c3), s, t in {0, 1/k, ..., 1}:
//         (k+1)² points. Both grids contain the corners and k−1 points on each edge, are inside the
//         (planar, convex) panel, and map to themselves when the corners are listed from another
//         start or in the other direction, so the cost does not depend on the listing.
template <class F>
void forEachSample(const std::vector<Eigen::Vector3d>& c, int k, F&& f) {
  const double inv = 1.0 / k;
  if (c.size() == 3) {
    for (int i = 0; i <= k; ++i)
      for (int j = 0; i + j <= k; ++j) {
        const double u = i * inv, v = j * inv, w = 1.0 - u - v;
        f(Eigen::Vector3d(u * c[0] + v * c[1] + std::max(w, 0.0) * c[2]));
      }
  } else if (c.size() == 4) {
    for (int i = 0; i <= k; ++i)
      for (int j = 0; j <= k; ++j) {
        const double s = i * inv, t = j * inv;
        f(Eigen::Vector3d((1 - s) * (1 - t) * c[0] + s * (1 - t) * c[1] + s * t * c[2] + (1 - s) * t * c[3]));
      }
  } else {
    throw InputError("panel has " + std::to_string(c.size()) + " corners; panels are triangles or quads");
  }
}

}  // namespace

Eigen::Vector3d panelNormal(const std::vector<Eigen::Vector3d>& c) { return panelNormal(c.data(), (int)c.size()); }

Eigen::Vector3d panelNormal(const Eigen::Vector3d* c, int count) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (int i = 0; i < count; ++i) n += c[i].cross(c[(i + 1) % count]);
  const double len = n.norm();
  if (!(len > 0) || !std::isfinite(len)) throw InputError("panel is degenerate (zero area or non-finite corners)");
  return n / len;
}

std::vector<Eigen::Vector3d> panelSamples(const std::vector<Eigen::Vector3d>& corners, int samplesPerEdge) {
  if (samplesPerEdge < 1)
    throw OptionsError("panel samples per edge = " + std::to_string(samplesPerEdge) + " is invalid (>= 1)");
  std::vector<Eigen::Vector3d> out;
  out.reserve(corners.size() == 3 ? size_t(samplesPerEdge + 1) * (samplesPerEdge + 2) / 2
                                  : size_t(samplesPerEdge + 1) * (samplesPerEdge + 1));
  forEachSample(corners, samplesPerEdge, [&](const Eigen::Vector3d& x) { out.push_back(x); });
  return out;
}

double PanelEnergy::maxDistance() const { return std::sqrt(max2_); }

double anglePenalty(double angleDeg) {
  if (!std::isfinite(angleDeg)) throw NumericError("angle penalty of a non-finite angle");
  double a = std::clamp(angleDeg, 0.0, kFullTurnDeg);
  if (a > kHalfTurnDeg) a = kFullTurnDeg - a;  // f(360 − A) = f(A)
  if (a >= 90.0) return 1.0;
  // 1 + ((90 − A)/w)²: C¹ at 90°, w chosen so that f(55°) = 1.2 (the paper's example); f(0°) ≈ 2.32.
  constexpr double kWidthDeg = 78.262379212492639;  // 35 / sqrt(0.2)
  const double t = (90.0 - a) / kWidthDeg;
  return 1.0 + t * t;
}

}  // namespace zome
