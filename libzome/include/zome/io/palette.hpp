#pragma once
/// @file palette.hpp
/// The colours every exporter and the renderer share: Zometool strut colours, the ball colour,
/// and panel colours (per panel class, or triangle vs quad).
#include <array>
#include <cstdint>
#include <string>

#include "zome/lattice.hpp"

namespace zome::io {

/// An sRGB colour, 8 bits per channel.
struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
  std::string hex() const;  ///< "#rrggbb"
  double rf() const { return r / 255.0; }
  double gf() const { return g / 255.0; }
  double bf() const { return b / 255.0; }
};

/// Colour of a Zometool strut of colour c (blue, yellow, red).
Rgb strutColor(Color c);
/// Colour of a Zometool ball (white, drawn light grey so it shows on white paper).
Rgb ballColor();

/// How panels are coloured in mesh exports and pictures.
enum class PanelColoring {
  ByShape,  ///< triangles one colour, quads another
  ByClass,  ///< one colour per panel class of P (T01..Q118), stable across models
};

/// Colour of a panel of class `panelClass` (index into PanelTable::classes(); -1 = unknown)
/// with `corners` corners under the given colouring.
Rgb panelColor(PanelColoring coloring, int panelClass, int corners);

}  // namespace zome::io
