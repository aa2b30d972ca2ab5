// libFuzzer target: the surface readers (OBJ, OFF, PLY, STL), the inspection report and the
// input repairs' soup steps must answer every byte string with a result or a zome::Error, never
// a crash, a hang or a sanitizer report. The first byte chooses the format ('o' obj, 'f' off,
// 'p' ply, 's' stl; other values by value mod 4), the rest is the file.
#include <cstddef>
#include <cstdint>
#include <string>

#include "zome/error.hpp"
#include "zome/inspect.hpp"
#include "zome/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const char* kFormats[] = {"obj", "off", "ply", "stl"};
  const char tag = (char)data[0];
  const char* format = tag == 'o' ? "obj" : tag == 'f' ? "off" : tag == 'p' ? "ply" : tag == 's' ? "stl" : kFormats[data[0] % 4];
  const std::string content(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    const zome::PolygonSoup soup = zome::parsePolygonSoup(content, format, "fuzz");
    const zome::MeshReport report = zome::inspectPolygons(soup);
    (void)report.toJson().dump();
    (void)report.toText();
    if (soup.faces.size() < 5000) (void)zome::surfaceFromPolygons(soup);
  } catch (const zome::Error&) {
  }
  return 0;
}
