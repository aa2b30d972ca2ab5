#include "zome/io/palette.hpp"

#include <cmath>
#include <cstdio>

namespace zome::io {

std::string Rgb::hex() const {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", r, g, b);
  return buf;
}

Rgb strutColor(Color c) {
  switch (c) {
    case Color::Blue: return {0, 104, 180};
    case Color::Yellow: return {240, 180, 0};
    case Color::Red: return {200, 20, 30};
  }
  return {128, 128, 128};
}

Rgb ballColor() { return {225, 225, 225}; }

namespace {

Rgb hsv(double h, double s, double v) {
  h = std::fmod(h, 1.0) * 6.0;
  const int i = (int)std::floor(h);
  const double f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (i % 6) {
    case 0: r = v, g = t, b = p; break;
    case 1: r = q, g = v, b = p; break;
    case 2: r = p, g = v, b = t; break;
    case 3: r = p, g = q, b = v; break;
    case 4: r = t, g = p, b = v; break;
    default: r = v, g = p, b = q; break;
  }
  auto c = [](double x) { return (uint8_t)std::lround(std::min(1.0, std::max(0.0, x)) * 255.0); };
  return {c(r), c(g), c(b)};
}

}  // namespace

Rgb panelColor(PanelColoring coloring, int panelClass, int corners) {
  if (coloring == PanelColoring::ByShape || panelClass < 0)
    return corners == 3 ? Rgb{236, 170, 120} : Rgb{130, 185, 215};
  // Golden-angle hue steps keep neighbouring class indices far apart on the colour wheel;
  // triangles are warmer and a little darker than quads so the two families stay apart.
  const double hue = 0.61803398874989485 * panelClass;
  return corners == 3 ? hsv(hue, 0.55, 0.92) : hsv(hue, 0.35, 0.95);
}

}  // namespace zome::io
