#include "zome/io/vzome.hpp"

#include <sstream>

#include "zome/io/atomic_file.hpp"
#include "zome/io/bom.hpp"

namespace zome::io {

namespace {

// vZome's point notation for the golden field: "ax bx ay by az bz" (a + bφ per coordinate).
std::string point(const GVec3& v) {
  const auto c = v.coefficients();
  std::string s;
  for (int i = 0; i < 6; ++i) s += (i ? " " : "") + std::to_string(c[i]);
  return s;
}

}  // namespace

std::string vzomeDocument(const ZomeModel& model) {
  requireExportable(model);
  const std::vector<ModelStrut> struts = modelStruts(model);
  std::ostringstream edits;
  int count = 0;
  auto edit = [&](const std::string& xml) {
    edits << "    " << xml << "\n";
    ++count;
  };
  const GVec3 origin{};
  bool originIsNode = false;
  for (const GVec3& n : model.nodes) originIsNode |= (n == origin);
  if (!originIsNode) {
    // vZome's document starts with a ball at the origin; remove it (SelectManifestation toggles,
    // so clear the selection first).
    edit("<DeselectAll/>");
    edit("<SelectManifestation point=\"" + point(origin) + "\"/>");
    edit("<Delete/>");
  }
  for (const GVec3& n : model.nodes) edit("<ShowPoint point=\"" + point(n) + "\"/>");
  for (const ModelStrut& s : struts)
    edit("<JoinPointPair start=\"" + point(model.nodes[s.from]) + "\" end=\"" + point(model.nodes[s.to]) + "\"/>");
  for (const auto& panel : model.panels) {
    edit("<DeselectAll/>");
    for (int v : panel) edit("<SelectManifestation point=\"" + point(model.nodes[v]) + "\"/>");
    // The form vZome itself writes for its Polygon command.
    edit("<Polygon><Boolean attrName=\"org.vorthmann.zome.editor.Command.LOADING_FROM_FILE\" value=\"true\"/></Polygon>");
  }
  edit("<DeselectAll/>");

  std::ostringstream doc;
  doc << "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n"
      << "<!-- written by libzome: " << model.nodes.size() << " balls, " << struts.size() << " struts, "
      << model.panels.size() << " panels -->\n"
      << "<vzome:vZome xmlns:vzome=\"http://xml.vzome.com/vZome/4.0.0/\" field=\"golden\">\n"
      << "  <EditHistory editNumber=\"" << count << "\">\n"
      << edits.str() << "  </EditHistory>\n"
      << "</vzome:vZome>\n";
  return doc.str();
}

void writeVZome(const ZomeModel& model, const std::string& path) { writeFileAtomically(path, vzomeDocument(model)); }

}  // namespace zome::io
