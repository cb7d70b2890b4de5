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
