// libFuzzer target: the input repairs (zome/input_repair.hpp) on every polygon soup the readers
// accept: a usable disk or a zome::Error, never a crash, and a returned mesh is a disk. The
// first byte chooses the format (as in fuzz_mesh_readers), the second the cut mode.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "zome/error.hpp"
#include "zome/input_repair.hpp"
#include "zome/inspect.hpp"
#include "zome/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  static const char* kFormats[] = {"obj", "off", "ply", "stl"};
  const char tag = (char)data[0];
  const char* format = tag == 'o' ? "obj" : tag == 'f' ? "off" : tag == 'p' ? "ply" : tag == 's' ? "stl" : kFormats[data[0] % 4];
  zome::PrepareOptions options;
  switch (data[1] % 4) {
    case 1: options.cut.mode = zome::CutOptions::Mode::Auto; break;
    case 2: options.cut.mode = zome::CutOptions::Mode::Vertex; options.cut.vertex = data[1] / 4; break;
    case 3: options.cut.mode = zome::CutOptions::Mode::Plane; options.cut.planeNormal = {0.3, 1, 0.2}; break;
    default: break;
  }
  const std::string content(reinterpret_cast<const char*>(data + 2), size - 2);
  try {
    const zome::PolygonSoup soup = zome::parsePolygonSoup(content, format, "fuzz");
    if (soup.faces.size() > 2000 || soup.points.size() > 4000) return 0;
    const zome::PreparedSurface p = zome::prepareSurface(soup, options);
    zome::PolygonSoup result;
    for (auto v : p.mesh.vertices()) result.points.emplace_back(p.mesh.point(v)[0], p.mesh.point(v)[1], p.mesh.point(v)[2]);
    for (auto f : p.mesh.faces()) {
      std::vector<int> face;
      for (auto v : p.mesh.fv_range(f)) face.push_back(v.idx());
      result.faces.push_back(face);
    }
    if (!zome::inspectPolygons(result).isDisk()) std::abort();
  } catch (const zome::Error&) {
  }
  return 0;
}
