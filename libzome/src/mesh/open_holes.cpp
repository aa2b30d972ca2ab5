#include "zome/openmesh_gcc_warning.hpp"  // first: silences a GCC 12 false positive in OpenMesh
#include "zome/open_holes.hpp"

#include "projection_cache.hpp"
#include "zome/check.hpp"
#include "zome/lattice.hpp"
#include "zome/panels.hpp"

namespace zome {

namespace {

// `m` without the panels marked in `drop`, and without the nodes only they used (the others keep
// their order); extra.panel_classes follows the panels.
ZomeModel without(const ZomeModel& m, const std::vector<char>& drop) {
  ZomeModel out;
  out.transform = m.transform;
  out.extra = m.extra;
  std::vector<char> used(m.nodes.size(), 0);
  for (size_t p = 0; p < m.panels.size(); ++p)
    if (!drop[p])
      for (int v : m.panels[p]) used[v] = 1;
  std::vector<int> remap(m.nodes.size(), -1);
  for (size_t v = 0; v < m.nodes.size(); ++v)
    if (used[v]) {
      remap[v] = (int)out.nodes.size();
      out.nodes.push_back(m.nodes[v]);
    }
  const bool classes = m.extra.contains("panel_classes") && m.extra["panel_classes"].is_array() &&
                       m.extra["panel_classes"].size() == m.panels.size();
  nlohmann::json cls = nlohmann::json::array();
  for (size_t p = 0; p < m.panels.size(); ++p) {
    if (drop[p]) continue;
    std::vector<int> face;
    for (int v : m.panels[p]) face.push_back(remap[v]);
    out.panels.push_back(std::move(face));
    if (classes) cls.push_back(m.extra["panel_classes"][p]);
  }
  if (classes) out.extra["panel_classes"] = cls;
  return out;
}

// `m` with each quad split into two triangles along a diagonal that is a strut where `splitHalf`
// holds for one of the halves; extra.panel_classes follows. `count` receives the quads split.
template <class Predicate>
ZomeModel splitQuadsOverHoles(const ZomeModel& m, const Predicate& splitHalf, int& count) {
  count = 0;
  const PanelTable& table = PanelTable::instance();
  const bool classes = m.extra.contains("panel_classes") && m.extra["panel_classes"].is_array() &&
                       m.extra["panel_classes"].size() == m.panels.size();
  ZomeModel out = m;
  out.panels.clear();
  nlohmann::json cls = nlohmann::json::array();
  for (size_t p = 0; p < m.panels.size(); ++p) {
    const std::vector<int>& f = m.panels[p];
    bool done = false;
    for (int i = 0; f.size() == 4 && i < 2 && !done; ++i) {
      const std::vector<int> a{f[i], f[i + 1], f[(i + 2) % 4]}, b{f[(i + 2) % 4], f[(i + 3) % 4], f[i]};
      if (!Lattice::instance().strutFor(m.nodes[f[(i + 2) % 4]] - m.nodes[f[i]])) continue;
      const int ca = table.classify({m.nodes[a[0]], m.nodes[a[1]], m.nodes[a[2]]});
      const int cb = table.classify({m.nodes[b[0]], m.nodes[b[1]], m.nodes[b[2]]});
      if (ca < 0 || cb < 0 || !(splitHalf(m, a) || splitHalf(m, b))) continue;
      out.panels.push_back(a);
      out.panels.push_back(b);
      if (classes) {
        cls.push_back(ca);
        cls.push_back(cb);
      }
      ++count;
      done = true;
    }
    if (done) continue;
    out.panels.push_back(f);
    if (classes) cls.push_back(m.extra["panel_classes"][p]);
  }
  if (classes) out.extra["panel_classes"] = cls;
  return out;
}

}  // namespace

nlohmann::json OpenHolesResult::toJson() const {
  nlohmann::json hs = nlohmann::json::array();
  for (const HoleOpening& h : holes)
    hs.push_back({{"hole", h.hole},
                  {"area", h.area},
                  {"larger_than_a_panel", h.largerThanAPanel},
                  {"opened", h.opened},
                  {"panels_removed", h.panelsRemoved},
                  {"what", h.why}});
  return {{"opened", opened}, {"quads_split", quadsSplit}, {"holes", hs}};
}

OpenHolesResult openLargeHoles(ZomeModel& model, const TriMesh& surface, const std::vector<std::vector<int>>& patches,
                               double b0World) {
  OpenHolesResult out;
  out.surfaceWithoutOpened = surface;
  if (patches.empty() || model.panels.empty()) return out;
  std::vector<int> holeOf(surface.n_faces(), -1);
  std::vector<double> area(patches.size(), 0.0);
  for (size_t k = 0; k < patches.size(); ++k)
    for (int f : patches[k])
      if (f >= 0 && f < (int)surface.n_faces()) {
        holeOf[(size_t)f] = (int)k;
        area[k] += faceArea(surface, TriMesh::FaceHandle(f));
      }
  // The hole every point of a panel (corners and centroid) projects into, or -1.
  const detail::MeshProjector projector(surface);
  auto holeUnder = [&](const ZomeModel& m, const std::vector<int>& panel) {
    std::vector<Eigen::Vector3d> pts;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int v : panel) {
      pts.push_back(m.worldPosition(v));
      c += pts.back();
    }
    pts.push_back(c / (double)panel.size());
    int hole = -2;
    for (const Eigen::Vector3d& x : pts) {
      const int f = projector.project(x).face;
      const int h = f >= 0 ? holeOf[(size_t)f] : -1;
      if (h < 0 || (hole != -2 && h != hole)) return -1;
      hole = h;
    }
    return hole;
  };
  // A quad whose diagonal is a strut and one of whose two halves lies entirely over a hole larger
  // than a panel is split into its two triangles first (the growth may have merged them,
  // GrowOptions::mergeTriangles), so the half over the hole is removed as the triangle it was.
  ZomeModel split = splitQuadsOverHoles(model, [&](const ZomeModel& m, const std::vector<int>& half) {
    const int h = holeUnder(m, half);
    return h >= 0 && area[(size_t)h] > b0World * b0World;
  }, out.quadsSplit);
  std::vector<int> over(split.panels.size(), -1);
  for (size_t p = 0; p < split.panels.size(); ++p) over[p] = holeUnder(split, split.panels[p]);
  const long already = model.extra.contains("openHoles") && model.extra["openHoles"].is_number_integer()
                           ? model.extra["openHoles"].get<long>()
                           : 0;
  std::vector<char> drop(split.panels.size(), 0);
  ZomeModel current = split;
  for (size_t k = 0; k < patches.size(); ++k) {
    HoleOpening h;
    h.hole = (int)k;
    h.area = area[k];
    h.largerThanAPanel = area[k] > b0World * b0World;
    int count = 0;
    for (size_t p = 0; p < over.size(); ++p) count += over[p] == (int)k ? 1 : 0;
    if (!h.largerThanAPanel) {
      h.why = "smaller than a panel: covered";
    } else if (count == 0) {
      h.why = "no panel lies entirely over it: covered";
    } else {
      std::vector<char> trial = drop;
      for (size_t p = 0; p < over.size(); ++p)
        if (over[p] == (int)k) trial[p] = 1;
      ZomeModel candidate = without(split, trial);
      candidate.extra["openHoles"] = already + out.opened + 1;
      const CheckReport check = checkModel(candidate);
      if (check.ok()) {
        drop = trial;
        current = std::move(candidate);
        ++out.opened;
        h.opened = true;
        h.panelsRemoved = count;
        h.why = "left open: the " + std::to_string(count) + " panels over it were removed";
      } else {
        h.why = "covered: removing the " + std::to_string(count) + " panels over it leaves an invalid model (" +
                check.violations.front().kind + ")";
      }
    }
    out.holes.push_back(std::move(h));
  }
  if (out.opened == 0) {
    out.quadsSplit = 0;  // nothing opened: the model stays as it was grown
    return out;
  }
  model = std::move(current);
  TriMesh& s = out.surfaceWithoutOpened;
  s.request_face_status();
  s.request_edge_status();
  s.request_vertex_status();
  for (const HoleOpening& h : out.holes)
    if (h.opened)
      for (int f : patches[(size_t)h.hole]) s.delete_face(TriMesh::FaceHandle(f), true);
  s.garbage_collection();
  return out;
}

}  // namespace zome
