// `zome info`: facts of the exact Zome system (directions, struts, planes, panel set P, table).
#include <cstdio>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "zome/lattice.hpp"
#include "zome/panels.hpp"
#include "zome/planes.hpp"

namespace zome::cli {

namespace {

std::string kindsName(const PanelClass& c) {
  std::string s;
  for (const StrutKind& k : c.edgeKinds) s += k.name();
  return s;
}

nlohmann::ordered_json factsJson(bool withClasses) {
  const Lattice& L = Lattice::instance();
  const PlaneSet& P = PlaneSet::instance();
  const PanelTable& T = PanelTable::instance();
  nlohmann::ordered_json j;
  j["directions"] = {{"total", kNumDirections},
                     {"blue", L.count(Color::Blue)},
                     {"yellow", L.count(Color::Yellow)},
                     {"red", L.count(Color::Red)}};
  nlohmann::ordered_json lengths = nlohmann::ordered_json::object();
  for (int c = 0; c < 3; ++c)
    for (int l = 0; l < kNumLengths; ++l) {
      const StrutKind k{(Color)c, l};
      int d = 0;
      while (L.direction(d).color != k.color) ++d;
      lengths[k.name()] = L.strutLength(Strut{d, l});
    }
  j["struts"] = {{"directed", kNumStruts}, {"kinds", kNumStrutKinds}, {"lengths", lengths}};
  const auto perType = P.countsPerType();
  nlohmann::ordered_json types = nlohmann::ordered_json::array();
  for (int t = 1; t <= kNumPlaneTypes; ++t)
    for (const Plane& p : P.planes())
      if (p.type == t) {
        types.push_back({{"type", t},
                         {"planes", perType[t - 1]},
                         {"blue_axes", p.blueAxes},
                         {"yellow_axes", p.yellowAxes},
                         {"red_axes", p.redAxes},
                         {"normal", p.normalDirection >= 0 ? colorName(L.direction(p.normalDirection).color) : "none"}});
        break;
      }
  j["planes"] = {{"total", P.planes().size()}, {"per_type", perType}, {"types", types}};
  j["triangles"] = T.triangleCount();
  j["quads"] = T.quadCount();
  j["parallelograms"] = T.parallelogramCount();
  j["non_parallelograms"] = T.quadCount() - T.parallelogramCount();
  j["shapes"] = T.shapeCount();
  j["table_average"] = {{"triangles", T.averageTriangles()}, {"quads", T.averageQuads()}};
  j["table_total"] = {{"triangles", T.totalTrianglePlacements()}, {"quads", T.totalQuadPlacements()}};
  j["table_build_seconds"] = T.buildSeconds();
  if (withClasses) {
    nlohmann::ordered_json classes = nlohmann::ordered_json::array();
    for (const PanelClass& c : T.classes())
      classes.push_back({{"name", c.name},
                         {"corners", c.corners},
                         {"edges", kindsName(c)},
                         {"parallelogram", c.parallelogram},
                         {"shapes", c.shapes},
                         {"placements", c.placements}});
    j["classes"] = classes;
  }
  return j;
}

void printText(const nlohmann::ordered_json& j, std::ostream& out) {
  const auto& d = j["directions"];
  out << "Zome system (vZome default orientation, b0 = 2+2phi along +x)\n";
  out << "  directions  " << d["total"] << " slots: " << d["blue"] << " blue, " << d["yellow"] << " yellow, "
      << d["red"] << " red\n";
  out << "  struts      " << j["struts"]["directed"] << " directed (direction x length), 9 kinds, lengths:";
  for (const auto& [name, len] : j["struts"]["lengths"].items()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, " %s %.3f", name.c_str(), len.get<double>());
    out << buf;
  }
  out << "\n  planes      " << j["planes"]["total"] << " in 6 types\n";
  for (const auto& t : j["planes"]["types"])
    out << "    type " << t["type"] << ": " << t["planes"] << " planes, normal to "
        << t["normal"].get<std::string>() << ", in-plane axes " << t["blue_axes"] << " blue " << t["yellow_axes"]
        << " yellow " << t["red_axes"] << " red\n";
  out << "  panels P    " << j["triangles"] << " triangles, " << j["quads"] << " quads (" << j["non_parallelograms"]
      << " non-parallelograms + " << j["parallelograms"] << " parallelogram sequences), " << j["shapes"]
      << " distinct shapes\n";
  char buf[160];
  std::snprintf(buf, sizeof buf, "  table       per strut on average %.2f triangles and %.2f quads (%ld + %ld placements, built in %.3f s)\n",
                j["table_average"]["triangles"].get<double>(), j["table_average"]["quads"].get<double>(),
                j["table_total"]["triangles"].get<long>(), j["table_total"]["quads"].get<long>(),
                j["table_build_seconds"].get<double>());
  out << buf;
  if (j.contains("classes")) {
    out << "  classes     name edges placements shapes\n";
    for (const auto& c : j["classes"])
      out << "    " << c["name"].get<std::string>() << " " << c["edges"].get<std::string>()
          << (c["parallelogram"].get<bool>() ? " (parallelogram)" : "") << " " << c["placements"] << " "
          << c["shapes"] << "\n";
  }
}

}  // namespace

int runInfo(int argc, char** argv) {
  Args args(argc, argv, "zome info [--json] [--classes]",
            {{"--json", "", "print the facts as one JSON object (default: human-readable text)"},
             {"--classes", "", "also list the 147 panel classes (name, edge kinds, placements, shapes)"}},
            0, 0);
  if (args.done()) return kOk;
  if (!args.ok()) return kUsage;
  const nlohmann::ordered_json j = factsJson(args.has("--classes"));
  if (args.has("--json"))
    std::cout << j.dump(2) << "\n";
  else
    printText(j, std::cout);
  return kOk;
}

}  // namespace zome::cli
