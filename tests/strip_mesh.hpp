#pragma once
/// @file strip_mesh.hpp
/// A flat strip, `length` × `width` in the XY plane, as an OBJ file: a narrow surface where a
/// larger b0 leaves no panel room at the start (the faces correction's tests, CLI and studio).
#include <fstream>
#include <string>

namespace testdata {  // not zome::test: the CLI tests have a function named zome

/// Writes the strip as a regular grid of 10 vertices per unit length, two triangles per cell.
inline void writeStripObj(const std::string& path, double length, double width) {
  std::ofstream out(path);
  const int nx = (int)(10 * length), ny = (int)(10 * width);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) out << "v " << length * i / nx << " " << width * j / ny << " 0\n";
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i + 1, b = a + 1, c = a + nx + 1, d = c + 1;
      out << "f " << a << " " << b << " " << d << "\nf " << a << " " << d << " " << c << "\n";
    }
}

}  // namespace testdata
