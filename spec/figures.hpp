#pragma once
// The paper's figures as meshes built in code (used by several definition suites). Every
// count quoted in the suites is derived by hand in their comments.
#include "checker_support.hpp"

namespace funsheet::test {

/// Fig. 2 kind of swept mesh: the 5-quad "pillowed square" (a centre quad [4,5,6,7] in the
/// square [0,3]^2 and one quad between each of its sides and the square's side) swept
/// through `layers` layers. 2D quads: 0 centre, 1 bottom, 2 right, 3 top, 4 left.
inline HexMesh swept_pillowed_square(int layers) {
  std::vector<std::array<double, 2>> p{{0, 0}, {3, 0}, {3, 3}, {0, 3},
                                       {1, 1}, {2, 1}, {2, 2}, {1, 2}};
  std::vector<std::array<Index, 4>> q{
      {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  return extrude(p, q, layers);
}

/// Fig. 5 in 3D: a 2D quad mesh of the rectangle [-1.2, 1] x [-1.2, 0.7] whose dual curve A
/// enters through the top side, runs down, loops around and crosses itself in the quad X
/// next to the top, then leaves through the right side; two straight dual curves L
/// (vertical) and H (horizontal) cross the loop. Swept through one layer.
///   Dual arrangement (crossing = quad): X = A x A, P1 = L x A(loop top), P2 = L x A(loop
///   bottom), Q1 = H x A(loop left), Q2 = H x L, Q3 = H x A(loop right).
///   Nodes (regions): 0 R1 (1,.7), 1 R2 (-.25,.7), 2 R3 (-1.2,.7), 3 R4 (-1.2,-1.2),
///   4 R5 (1,-1.2), 5 R6 (1,-.25), 6 (-.75,-.25), 7 (-.25,-.25), 8 (-.75,-.75), 9 (-.25,-.75).
///   Hexes: 0 X, 1 P1, 2 P2, 3 Q1, 4 Q2, 5 Q3.
inline HexMesh fig5_self_intersecting() {
  std::vector<std::array<double, 2>> p{{1, .7},     {-.25, .7},   {-1.2, .7},  {-1.2, -1.2},
                                       {1, -1.2},   {1, -.25},    {-.75, -.25}, {-.25, -.25},
                                       {-.75, -.75}, {-.25, -.75}};
  std::vector<std::array<Index, 4>> q{
      {0, 1, 7, 5}, {1, 2, 6, 7}, {9, 8, 3, 4}, {6, 2, 3, 8}, {7, 6, 8, 9}, {5, 7, 9, 4}};
  return extrude(p, q, 1);
}

/// The extruded L: unit cells (0,0), (1,0), (0,1) of the plane, one layer, refined `r`
/// times per unit (r x r cells per unit square, r layers in z).
inline HexMesh l_shape(int r) {
  std::vector<std::array<int, 3>> cells;
  for (int k = 0; k < r; ++k)
    for (int j = 0; j < 2 * r; ++j)
      for (int i = 0; i < 2 * r; ++i)
        if (i < r || j < r) cells.push_back({i, j, k});
  return voxel_mesh(cells);
}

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
