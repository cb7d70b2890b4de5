#pragma once
// The paper's figures as meshes built in code (used by several definition suites). Every
// count quoted in the suites is derived by hand in their comments. The builders live in
// src/mesh/examples (shared with `funsheet example` and paper_figures/); their comments
// there give the node, quad and hex numbering the suites rely on.
#include "checker_support.hpp"
#include "mesh/examples.hpp"

namespace funsheet::test {

using funsheet::examples::fig5_self_intersecting;  // Fig. 5 in 3D
using funsheet::examples::l_shape;                 // the extruded L, refined r times
using funsheet::examples::swept_pillowed_square;   // Fig. 2 kind of swept mesh

}  // namespace funsheet::test

namespace funsheet::test {

/// Fig. 11a: a 2x1x1 grid of [0,2]x[0,1]x[0,1] whose middle nodes are moved so that the
/// node (1,-.5,2) is a 4-valent vertex in 2 hexes: the top becomes two planes z = 1 + x and
/// z = 3 - x meeting along a ridge (1, y, 2), the front two planes y = -x/2 and
/// y = -(2-x)/2 meeting along a vertical ridge x = 1. 8 surfaces: 2 roofs, 2 fronts, back,
/// bottom, left, right.
inline HexMesh fig11a_vertex_in_two_hexes() {
  HexMesh m = box_grid(2, 1, 1, {2, 1, 1});
  GridIds id{2, 1, 1};
  m.nodes[id.node(1, 0, 0)] = {1, -.5, 0};
  m.nodes[id.node(1, 0, 1)] = {1, -.5, 2};
  m.nodes[id.node(1, 1, 1)] = {1, 1, 2};
  return m;
}

/// Fig. 11b: a 2x2x1 grid of [0,2]x[0,2]x[0,1] whose top centre node is raised to (1,1,2):
/// the 4 top quads tilt 48 degrees from each other and meet at a 4-valent vertex in 4 hexes.
inline HexMesh fig11b_vertex_in_four_hexes() {
  HexMesh m = box_grid(2, 2, 1, {2, 2, 1});
  m.nodes[GridIds{2, 2, 1}.node(1, 1, 1)].z = 2;
  return m;
}

/// Fig. 7 right: an inverted T in the plane (4 x 2 unit cells with the middle 2 x 1 on top),
/// refined by 2 (cells i in 0..7, j in 0..3, kept when j < 2 or 2 <= i < 6), one layer.
inline HexMesh inverted_t() {
  std::vector<std::array<int, 3>> cells;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 8; ++i)
      if (j < 2 || (i >= 2 && i < 6)) cells.push_back({i, j, 0});
  return voxel_mesh(cells);
}

}  // namespace funsheet::test
