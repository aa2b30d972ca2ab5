// libFuzzer target: the vZome writer on every model the .zome.json reader accepts. It must
// answer with a document or a zome::Error (an invalid model is refused), never crash; the
// document reads back: its ShowPoint edits give exactly the model's nodes, in order, with their
// exact golden coordinates, and its tags balance.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "zome/error.hpp"
#include "zome/io/model_json.hpp"
#include "zome/io/vzome.hpp"

namespace {

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  zome::ZomeModel model;
  try {
    model = zome::io::modelFromText(text, "fuzz.zome.json");
  } catch (const zome::Error&) {
    return 0;
  }
  std::string doc;
  try {
    doc = zome::io::vzomeDocument(model);
  } catch (const zome::Error&) {
    return 0;
  }
  // Every element that opens is closed: as many '<' as '>' outside attribute values, which the
  // writer never fills with markup characters.
  if (count(doc, "<") != count(doc, ">")) std::abort();
  if (doc.find("<vzome:vZome") == std::string::npos) std::abort();
  // Read the balls back.
  std::vector<std::array<long long, 6>> balls;
  const std::string show = "<ShowPoint point=\"";
  for (size_t at = doc.find(show); at != std::string::npos; at = doc.find(show, at + 1)) {
    std::istringstream in(doc.substr(at + show.size(), doc.find('"', at + show.size()) - at - show.size()));
    std::array<long long, 6> c{};
    for (auto& x : c)
      if (!(in >> x)) std::abort();
    balls.push_back(c);
  }
  if (balls.size() != model.nodes.size()) std::abort();
  for (size_t i = 0; i < balls.size(); ++i) {
    const auto c = model.nodes[i].coefficients();
    for (int k = 0; k < 6; ++k)
      if ((long long)c[k] != balls[i][(size_t)k]) std::abort();
  }
  return 0;
}
