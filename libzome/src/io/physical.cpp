#include "zome/io/physical.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "zome/error.hpp"

namespace zome::io {

double b0Millimetres() { return Lattice::b0Length() * kMmPerLatticeUnit; }

double strutMillimetres(StrutKind kind) {
  const Lattice& lat = Lattice::instance();
  // Any slot of the colour has the same length; take the first one of that colour.
  for (const Direction& d : lat.directions())
    if (d.color == kind.color) return lat.strutLength(Strut{d.index, kind.length}) * kMmPerLatticeUnit;
  return 0;
}

double parseLengthMetres(const std::string& text, const std::string& what) {
  auto fail = [&](const std::string& why) -> double {
    throw OptionsError(what + " '" + text + "': " + why + " (expected a positive number with a unit m, cm, mm or in, e.g. 1.4m)");
  };
  size_t b = 0, e = text.size();
  while (b < e && std::isspace((unsigned char)text[b])) ++b;
  while (e > b && std::isspace((unsigned char)text[e - 1])) --e;
  const std::string s = text.substr(b, e - b);
  if (s.empty()) return fail("empty");
  // Split the number from the unit: the unit is the trailing run of letters.
  size_t u = s.size();
  while (u > 0 && std::isalpha((unsigned char)s[u - 1])) --u;
  std::string number = s.substr(0, u), unit = s.substr(u);
  while (!number.empty() && std::isspace((unsigned char)number.back())) number.pop_back();
  for (char& c : unit) c = (char)std::tolower((unsigned char)c);
  if (unit.empty()) return fail("missing unit");
  double factor = 0;
  if (unit == "m") factor = 1.0;
  else if (unit == "cm") factor = 0.01;
  else if (unit == "mm") factor = 0.001;
  else if (unit == "in") factor = 0.0254;
  else return fail("unknown unit '" + unit + "'");
  if (number.empty()) return fail("missing number");
  char* end = nullptr;
  const double v = std::strtod(number.c_str(), &end);
  if (end == number.c_str() || *end != '\0') return fail("malformed number '" + number + "'");
  if (!std::isfinite(v) || v <= 0) return fail("must be positive and finite");
  const double metres = v * factor;
  if (!std::isfinite(metres) || metres <= 0) return fail("must be positive and finite");
  return metres;
}

std::string formatMillimetres(double mm) {
  char buf[64];
  if (!std::isfinite(mm)) return "?";
  if (std::fabs(mm) >= 1000.0)
    std::snprintf(buf, sizeof buf, "%.3g m", mm / 1000.0);
  else if (std::fabs(mm) >= 100.0)
    std::snprintf(buf, sizeof buf, "%.0f mm", mm);
  else
    std::snprintf(buf, sizeof buf, "%.3g mm", mm);
  return buf;
}

PhysicalSize physicalSize(const ZomeModel& model) {
  PhysicalSize size;
  size.b0Mm = b0Millimetres();
  if (model.nodes.empty()) return size;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  for (const GVec3& n : model.nodes) {
    const Eigen::Vector3d p = model.transform.rotation * n.toDouble() * kMmPerLatticeUnit;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  size.minMm = lo;
  size.maxMm = hi;
  return size;
}

double partsScaleForSize(const PhysicalSize& size, SizeAxis axis, double targetMetres) {
  if (!std::isfinite(targetMetres) || targetMetres <= 0)
    throw OptionsError("real size must be positive and finite, got " + std::to_string(targetMetres) + " m");
  const double extentMm = axis == SizeAxis::Width ? size.widthMm() : size.heightMm();
  if (!(extentMm > 0))
    throw OptionsError(std::string("the model has no ") + (axis == SizeAxis::Width ? "width (world X" : "height (world Y") +
                       " extent), so it cannot be scaled to a real " + (axis == SizeAxis::Width ? "width" : "height"));
  return targetMetres * 1000.0 / extentMm;
}

double b0WorldForPhysicalSize(double surfaceExtentWorld, double targetMetres) {
  if (!std::isfinite(surfaceExtentWorld) || surfaceExtentWorld <= 0)
    throw OptionsError("surface extent must be positive and finite, got " + std::to_string(surfaceExtentWorld));
  if (!std::isfinite(targetMetres) || targetMetres <= 0)
    throw OptionsError("physical size must be positive and finite, got " + std::to_string(targetMetres) + " m");
  return surfaceExtentWorld * (b0Millimetres() / 1000.0) / targetMetres;
}

}  // namespace zome::io
