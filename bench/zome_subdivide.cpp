// zome_subdivide IN OUT.off LEVELS: splits every triangle of a surface into four (edge midpoints),
// LEVELS times, and writes the result as OFF. The huge-input benchmark makes its 1M-triangle
// surface with it at run time (16 674 lion-head triangles × 4³ = 1 067 136), so no huge file is
// stored in the repository.
#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "zome/error.hpp"
#include "zome/mesh_io.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: zome_subdivide IN OUT.off LEVELS\n";
    return 2;
  }
  try {
    const zome::TriMesh mesh = zome::readSurface(argv[1]);
    std::vector<Eigen::Vector3d> points;
    for (auto v : mesh.vertices()) points.emplace_back(mesh.point(v)[0], mesh.point(v)[1], mesh.point(v)[2]);
    std::vector<std::array<int, 3>> tris;
    for (auto f : mesh.faces()) {
      std::array<int, 3> t{};
      int k = 0;
      for (auto v : mesh.fv_range(f)) t[(size_t)k++] = v.idx();
      tris.push_back(t);
    }
    for (int level = std::stoi(argv[3]); level > 0; --level) {
      std::map<std::pair<int, int>, int> midpoint;
      auto mid = [&](int a, int b) {
        const auto key = std::minmax(a, b);
        auto [it, fresh] = midpoint.emplace(key, (int)points.size());
        if (fresh) points.push_back(0.5 * (points[(size_t)a] + points[(size_t)b]));
        return it->second;
      };
      std::vector<std::array<int, 3>> next;
      next.reserve(tris.size() * 4);
      for (const auto& t : tris) {
        const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
        next.push_back({t[0], ab, ca});
        next.push_back({ab, t[1], bc});
        next.push_back({ca, bc, t[2]});
        next.push_back({ab, bc, ca});
      }
      tris = std::move(next);
    }
    std::ofstream out(argv[2]);
    out.precision(17);
    out << "OFF\n" << points.size() << " " << tris.size() << " 0\n";
    for (const auto& p : points) out << p.x() << " " << p.y() << " " << p.z() << "\n";
    for (const auto& t : tris) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
    if (!out) throw zome::Error(std::string("cannot write ") + argv[2]);
    std::cout << argv[2] << ": " << points.size() << " vertices, " << tris.size() << " triangles\n";
  } catch (const std::exception& e) {
    std::cerr << "zome_subdivide: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
