#pragma once
// Meshes built in code for the surface-stage tests (grid disks, polar disks, caps, annuli) and a
// loader for the shared real surfaces.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <OpenMesh/Core/IO/MeshIO.hh>

#include "zome/trimesh.hpp"

namespace zome::testing {

inline TriMesh::Point P(double x, double y, double z) { return TriMesh::Point(x, y, z); }

/// A square grid of n × n cells over [-size/2, size/2]², z = height(x, y), faces CCW seen from +z.
/// Diagonals alternate with the cell parity so that the pattern is symmetric about the middle.
inline TriMesh gridDisk(int n, double size, const std::function<double(double, double)>& height = nullptr,
                        double xStretch = 1.0) {
  TriMesh m;
  std::vector<TriMesh::VertexHandle> v((n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = (double(i) / n - 0.5) * size * xStretch, y = (double(j) / n - 0.5) * size;
      v[j * (n + 1) + i] = m.add_vertex(P(x, y, height ? height(x, y) : 0.0));
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      auto a = v[j * (n + 1) + i], b = v[j * (n + 1) + i + 1], c = v[(j + 1) * (n + 1) + i + 1],
           d = v[(j + 1) * (n + 1) + i];
      const bool flip = ((i < n / 2) != (j < n / 2));
      if (!flip) {
        m.add_face(a, b, c);
        m.add_face(a, c, d);
      } else {
        m.add_face(a, b, d);
        m.add_face(b, c, d);
      }
    }
  return m;
}

/// A disk of `rings` rings around a centre vertex, `sectors` vertices per ring, radius `radius`,
/// mapped through `lift` (x, y) -> point. Rotationally symmetric by construction.
inline TriMesh polarDisk(int rings, int sectors, double radius,
                         const std::function<TriMesh::Point(double, double)>& lift = nullptr) {
  TriMesh m;
  auto add = [&](double x, double y) { return m.add_vertex(lift ? lift(x, y) : P(x, y, 0)); };
  const auto centre = add(0, 0);
  std::vector<std::vector<TriMesh::VertexHandle>> ring(rings);
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < sectors; ++s) {
      const double rad = radius * (r + 1) / rings;
      const double t = 2 * M_PI * (s + 0.5 * (r % 2)) / sectors;
      ring[r].push_back(add(rad * std::cos(t), rad * std::sin(t)));
    }
  for (int s = 0; s < sectors; ++s) m.add_face(centre, ring[0][s], ring[0][(s + 1) % sectors]);
  for (int r = 0; r + 1 < rings; ++r)
    for (int s = 0; s < sectors; ++s) {
      const int s1 = (s + 1) % sectors;
      if (r % 2 == 0) {
        m.add_face(ring[r][s], ring[r + 1][s], ring[r + 1][s1]);
        m.add_face(ring[r][s], ring[r + 1][s1], ring[r][s1]);
      } else {
        m.add_face(ring[r][s], ring[r + 1][s], ring[r][s1]);
        m.add_face(ring[r][s1], ring[r + 1][s], ring[r + 1][s1]);
      }
    }
  return m;
}

/// The upper hemisphere cap of radius R (polar angle up to maxPolarDeg), as a polar disk.
inline TriMesh sphereCap(int rings, int sectors, double R, double maxPolarDeg = 80.0) {
  const double maxT = maxPolarDeg * M_PI / 180.0;
  return polarDisk(rings, sectors, 1.0, [&](double x, double y) {
    const double r = std::sqrt(x * x + y * y);
    const double t = r * maxT;
    const double s = r > 0 ? R * std::sin(t) / r : 0.0;
    return P(x * s, y * s, R * std::cos(t));
  });
}

/// A flat annulus (two boundary loops).
inline TriMesh annulus(int sectors, double r0, double r1) {
  TriMesh m;
  std::vector<TriMesh::VertexHandle> in, out;
  for (int s = 0; s < sectors; ++s) {
    const double t = 2 * M_PI * s / sectors;
    in.push_back(m.add_vertex(P(r0 * std::cos(t), r0 * std::sin(t), 0)));
    out.push_back(m.add_vertex(P(r1 * std::cos(t), r1 * std::sin(t), 0)));
  }
  for (int s = 0; s < sectors; ++s) {
    const int s1 = (s + 1) % sectors;
    m.add_face(in[s], out[s], out[s1]);
    m.add_face(in[s], out[s1], in[s1]);
  }
  return m;
}

/// A closed tetrahedron.
inline TriMesh tetrahedron() {
  TriMesh m;
  auto a = m.add_vertex(P(0, 0, 0)), b = m.add_vertex(P(1, 0, 0)), c = m.add_vertex(P(0, 1, 0)),
       d = m.add_vertex(P(0, 0, 1));
  m.add_face(a, c, b);
  m.add_face(a, b, d);
  m.add_face(b, c, d);
  m.add_face(c, a, d);
  return m;
}

inline std::string sharedMesh(const std::string& name) { return std::string(ZOME_MESHES) + "/" + name; }

/// Reads a shared surface with OpenMesh; an empty mesh if it cannot be read.
inline TriMesh loadShared(const std::string& name) {
  TriMesh m;
  if (!OpenMesh::IO::read_mesh(m, sharedMesh(name))) m.clear();
  return m;
}

}  // namespace zome::testing
