// libFuzzer target: the .zome.json reader answers every byte string with a model or a
// zome::Error; a model it accepts writes back to text that reads back to the same model, and that
// text is a fixed point (write(read(write(m))) == write(m)).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "zome/error.hpp"
#include "zome/io/model_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  zome::ZomeModel model;
  try {
    model = zome::io::modelFromText(text, "fuzz.zome.json");
  } catch (const zome::Error&) {
    return 0;
  }
  const std::string once = zome::io::modelToText(model);
  const zome::ZomeModel again = zome::io::modelFromText(once, "written.zome.json");  // must not throw
  if (zome::io::modelToText(again) != once) std::abort();
  if (again.nodes.size() != model.nodes.size() || again.panels.size() != model.panels.size()) std::abort();
  return 0;
}
