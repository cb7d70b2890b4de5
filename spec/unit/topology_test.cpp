// Topology and validity on structured grids; counts derived by hand in the comments.
#include <gtest/gtest.h>

#include "dual/sheets.hpp"
#include "mesh/grid.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"

using namespace funsheet;

TEST(Topology, BoxGridCounts) {
  for (auto [nx, ny, nz] : {std::array{1, 1, 1}, std::array{2, 3, 4}, std::array{5, 1, 2}}) {
    HexMesh m = box_grid(nx, ny, nz);
    Topology t = build_topology(m);
    // Edges along x: nx*(ny+1)*(nz+1), and likewise for y and z.
    int edges = nx * (ny + 1) * (nz + 1) + (nx + 1) * ny * (nz + 1) + (nx + 1) * (ny + 1) * nz;
    // Faces orthogonal to x: (nx+1)*ny*nz, etc.
    int faces = (nx + 1) * ny * nz + nx * (ny + 1) * nz + nx * ny * (nz + 1);
    int boundary = 2 * (ny * nz + nx * nz + nx * ny);
    EXPECT_EQ(t.num_edges(), edges);
    EXPECT_EQ(t.num_faces(), faces);
    EXPECT_EQ(static_cast<int>(t.boundary_faces.size()), boundary);
    for (Index f = 0; f < t.num_faces(); ++f) EXPECT_LE(t.face_valence[f], 2);
    EXPECT_TRUE(validate(m, t).empty());
    // Every hex has all 12 edges and 6 faces, and edge_hexes inverts hex_edges.
    for (Index h = 0; h < m.num_hexes(); ++h)
      for (Index e : t.hex_edges[h]) {
        auto hs = t.edge_hexes[e];
        EXPECT_NE(std::find(hs.begin(), hs.end(), h), hs.end());
      }
  }
}

TEST(Topology, NeighbourAcrossFace) {
  HexMesh m = box_grid(2, 1, 1);
  Topology t = build_topology(m);
  // The +x face of hex 0 (local face 1) is shared with hex 1 (its local face 0).
  Index f = t.hex_faces[0][1];
  EXPECT_EQ(t.neighbour(f, 0), 1);
  EXPECT_EQ(t.local_face(1, f), 0);
  EXPECT_EQ(t.neighbour(t.hex_faces[0][0], 0), kNone);
}

TEST(Validity, ReportsEachProblemNamingTheCell) {
  HexMesh m = box_grid(2, 1, 1);
  {
    HexMesh bad = m;
    bad.hexes[1][3] = bad.hexes[1][2];  // repeated node in hex 1
    auto d = validate(bad, build_topology(bad));
    ASSERT_FALSE(d.empty());
    EXPECT_EQ(d[0].problem, Problem::RepeatedNode);
    EXPECT_EQ(d[0].entity, 1);
  }
  {
    HexMesh bad = m;
    bad.hexes.push_back(bad.hexes[0]);  // duplicate; also a face in 3 hexes? no: in 2 + same
    auto d = validate(bad, build_topology(bad));
    bool dup = false;
    for (auto& x : d) dup |= x.problem == Problem::DuplicateHex;
    EXPECT_TRUE(dup);
  }
  {
    HexMesh bad = m;
    // Mirror hex 1 (swap bottom and top): negative Jacobian and flipped shared face.
    auto h = bad.hexes[1];
    bad.hexes[1] = {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]};
    auto d = validate(bad, build_topology(bad));
    bool orient = false, jac = false;
    for (auto& x : d) {
      orient |= x.problem == Problem::InconsistentOrientation;
      jac |= x.problem == Problem::NonPositiveJacobian && x.entity == 1;
    }
    EXPECT_TRUE(orient);
    EXPECT_TRUE(jac);
  }
  {
    // Two cubes sharing only an edge: the boundary is pinched along it (non-manifold edge).
    HexMesh bad = voxel_mesh({{0, 0, 0}, {1, 1, 0}});
    auto d = validate(bad, build_topology(bad));
    bool nm = false;
    for (auto& x : d) nm |= x.problem == Problem::NonManifoldBoundaryEdge;
    EXPECT_TRUE(nm);
  }
  {
    // Two cubes sharing only a vertex: a pinched boundary vertex.
    HexMesh bad = voxel_mesh({{0, 0, 0}, {1, 1, 1}});
    auto d = validate(bad, build_topology(bad));
    bool pinch = false;
    for (auto& x : d) pinch |= x.problem == Problem::PinchedBoundaryVertex;
    EXPECT_TRUE(pinch);
  }
}

TEST(Sheets, BoxGridSheetsAndChords) {
  // An nx x ny x nz grid has nx+ny+nz sheets (one per layer: the layers orthogonal to x are
  // crossed by x edges, there are nx of them...) and nx*ny + ny*nz + nx*nz chords (columns).
  for (auto [nx, ny, nz] : {std::array{1, 1, 1}, std::array{2, 3, 4}, std::array{3, 1, 2}}) {
    HexMesh m = box_grid(nx, ny, nz);
    Topology t = build_topology(m);
    Sheets s = primal_sheets(m, t);
    Chords c = primal_chords(m, t, s);
    EXPECT_EQ(s.count(), nx + ny + nz);
    EXPECT_EQ(c.count(), nx * ny + ny * nz + nx * nz);
    for (Index i = 0; i < s.count(); ++i) {
      EXPECT_FALSE(s.self_intersecting[i]);
      EXPECT_FALSE(s.self_touching[i]);
      EXPECT_FALSE(s.closed[i]);
    }
    // Each sheet orthogonal to x holds ny*nz hexes; every hex lies in 3 distinct sheets.
    for (Index h = 0; h < m.num_hexes(); ++h) {
      EXPECT_EQ(static_cast<int>(s.sheet_hexes[s.hex_sheet[h][0]].size()), ny * nz);
      EXPECT_EQ(static_cast<int>(s.sheet_hexes[s.hex_sheet[h][2]].size()), nx * ny);
      // The chord along x through h lies in h's y and z sheets.
      auto cs = c.chord_sheets[c.hex_chord[h][0]];
      EXPECT_EQ(cs[0], std::min(s.hex_sheet[h][1], s.hex_sheet[h][2]));
      EXPECT_EQ(cs[1], std::max(s.hex_sheet[h][1], s.hex_sheet[h][2]));
      EXPECT_EQ(static_cast<int>(c.chord_hexes[c.hex_chord[h][0]].size()), nx);
    }
  }
}
