#pragma once
// Deterministic mesh makers for the refine/smooth/quality tests (spec/unit and properties):
// jittered and tangled box grids, with the box's 6 sides as surface labels.
#include <cmath>
#include <random>

#include "mesh/grid.hpp"
#include "mesh/labels.hpp"
#include "mesh/reference_hex.hpp"
#include "mesh/topology.hpp"

namespace funsheet::testing {

/// Surface label of a box grid's boundary face by the side it lies on: 2a for the side
/// x_a = 0, 2a + 1 for x_a = size_a (exact for an unjittered grid; by topology only, as the
/// labels of local faces 2a / 2a+1 of a box grid's boundary hexes are exactly these sides).
inline FaceLabels box_side_labels(const HexMesh& m) {
  Topology t = build_topology(m);
  FaceLabels l = no_labels(m);
  for (Index f : t.boundary_faces) {
    auto [h, lf] = t.face_hexes[f][0];
    l[h][lf] = lf;  // box_grid's hexes are axis-aligned: local face 2a+s is side 2a+s
  }
  return l;
}

/// The quads of the planes x = i and y = j of a box grid of unit cells, each from the side `sx`
/// (+1: the hex at x > i) and `sy` of its plane: a quad set that crosses itself along the line
/// x = i, y = j (ops/pillow.hpp, crossing_free_parts).
inline std::vector<HexFace> crossing_planes(const HexMesh& m, int i, int j, int sx, int sy) {
  std::vector<HexFace> F;
  for (Index h = 0; h < m.num_hexes(); ++h) {
    Vec3 c{0, 0, 0};
    for (Index v : m.hexes[h]) c += m.nodes[v] * 0.125;
    for (int lf = 0; lf < 6; ++lf) {
      Vec3 f{0, 0, 0};
      for (int k : ref::kFaces[lf]) f += m.nodes[m.hexes[h][k]] * 0.25;
      if (std::abs(f.x - i) < 1e-9 && std::abs(c.y - f.y) < 1e-9 && (c.x - i) * sx > 0) F.push_back({h, lf});
      if (std::abs(f.y - j) < 1e-9 && std::abs(c.x - f.x) < 1e-9 && (c.y - j) * sy > 0) F.push_back({h, lf});
    }
  }
  return F;
}

/// Whether node (i, j, k) of an (nx, ny, nz) box grid (box_grid's numbering) is interior.
inline bool grid_interior(int nx, int ny, int nz, Index n) {
  int i = n % (nx + 1), j = (n / (nx + 1)) % (ny + 1), k = n / ((nx + 1) * (ny + 1));
  return i > 0 && i < nx && j > 0 && j < ny && k > 0 && k < nz;
}

/// Moves every interior node of a box grid by a uniform random vector of at most
/// `amount` cell sizes per axis; boundary nodes move only within their side (tangentially,
/// by `amount` of the cell too, curve nodes along their curve), so the boundary stays on the
/// box. Returns the mesh.
inline HexMesh jittered_grid(int nx, int ny, int nz, Vec3 size, double amount,
                             std::mt19937& rng, bool jitter_boundary = true) {
  HexMesh m = box_grid(nx, ny, nz, size);
  std::uniform_real_distribution<double> u(-amount, amount);
  const int n[3] = {nx, ny, nz};
  const double h[3] = {size.x / nx, size.y / ny, size.z / nz};
  for (Index v = 0; v < m.num_nodes(); ++v) {
    int q[3] = {int(v % (nx + 1)), int((v / (nx + 1)) % (ny + 1)), int(v / ((nx + 1) * (ny + 1)))};
    double d[3];
    for (int a = 0; a < 3; ++a) {
      bool on_side = q[a] == 0 || q[a] == n[a];
      d[a] = (on_side || (!jitter_boundary && (q[(a + 1) % 3] == 0 || q[(a + 1) % 3] == n[(a + 1) % 3] ||
                                               q[(a + 2) % 3] == 0 || q[(a + 2) % 3] == n[(a + 2) % 3])))
                 ? 0.0
                 : u(rng) * h[a];
    }
    m.nodes[v] += Vec3{d[0], d[1], d[2]};
  }
  return m;
}

}  // namespace funsheet::testing
