#pragma once
// The paper's example meshes that need only mesh construction (Figs. 1-5, 10, 11, 13),
// built by the program, never by hand: structured grids, swept (extruded) quad meshes, and
// quad meshes dual to a given arrangement of chords (the paper's Sect. 2.1 view of the dual).
// Used by `funsheet example`, the figures (paper_figures/) and the spec tests.
#include <array>
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"

namespace funsheet {

/// A planar quad mesh (z ignored), quads counter-clockwise seen from +z.
struct QuadMesh2 {
  std::vector<std::array<double, 2>> nodes;
  std::vector<std::array<Index, 4>> quads;
};

/// Sweeps a planar quad mesh along +z into `layers` layers of total height `height`
/// (the sweeping of the paper's Fig. 2). Counter-clockwise quads give positive hexes.
HexMesh extrude(const QuadMesh2& q, int layers, double height);

/// A chord of a 2D arrangement: an axis-parallel polyline on integer points of the domain
/// [0,w] x [0,h], running from boundary to boundary or closed (first point == last).
using ChordPath = std::vector<std::array<int, 2>>;

/// The quad mesh dual to an arrangement of chords (paper Sect. 2.1: quads are the chords'
/// crossings, nodes the regions between them, edges the chord pieces between crossings;
/// a chord's end on the domain boundary is a boundary edge). A chord may cross itself, which
/// makes a quad traversed twice by one chord (Fig. 5). Node positions: region centroids,
/// boundary regions on the boundary (at the domain corner they contain), then Laplacian
/// smoothing of the interior nodes; the domain is scaled to [0,1] x [0, h/w].
/// Throws Error when the arrangement has no valid dual (a T-junction, a chord along the
/// boundary, a region met twice by one crossing).
QuadMesh2 dual_quad_mesh(int w, int h, const std::vector<ChordPath>& chords);

/// An O-grid quad mesh of the unit disc: a core x core square block and `rings` layers of
/// quads between it and the circle (4*core quads per ring).
QuadMesh2 ogrid_disc(int core, int rings);

/// A core x core square grid mapped onto the unit disc (its 4 corners on the circle), so the
/// circle is covered by the four outer rows of the grid (Fig. 4b).
QuadMesh2 mapped_disc(int n);

namespace examples {

/// A named example with the paper figure it illustrates.
struct Example {
  std::string name, figure, description;
  HexMesh (*build)();
};

/// Every example, in figure order.
const std::vector<Example>& all();
/// The example called `name`; throws Error listing the known names when there is none.
const Example& find(const std::string& name);

/// Fig. 2 kind of swept mesh: the 5-quad "pillowed square" (a centre quad [4,5,6,7] in the
/// square [0,3]^2 and one quad between each of its sides and the square's side) swept
/// through `layers` unit layers. 2D quads: 0 centre, 1 bottom, 2 right, 3 top, 4 left.
/// Its corners lie in two quads each: the cross-section of a Type 2 curve (Fig. 13b).
HexMesh swept_pillowed_square(int layers);

/// Fig. 5 in 3D: a 2D quad mesh of the rectangle [-1.2, 1] x [-1.2, 0.7] whose dual curve A
/// enters through the top side, runs down, loops around and crosses itself in the quad X
/// next to the top, then leaves through the right side; two straight dual curves L
/// (vertical) and H (horizontal) cross the loop. Swept through one unit layer.
///   Dual arrangement (crossing = quad): X = A x A, P1 = L x A(loop top), P2 = L x A(loop
///   bottom), Q1 = H x A(loop left), Q2 = H x L, Q3 = H x A(loop right).
///   Nodes (regions): 0 R1 (1,.7), 1 R2 (-.25,.7), 2 R3 (-1.2,.7), 3 R4 (-1.2,-1.2),
///   4 R5 (1,-1.2), 5 R6 (1,-.25), 6 (-.75,-.25), 7 (-.25,-.25), 8 (-.75,-.75), 9 (-.25,-.75).
///   Hexes: 0 X, 1 P1, 2 P2, 3 Q1, 4 Q2, 5 Q3.
HexMesh fig5_self_intersecting();

/// The extruded L: unit cells (0,0), (1,0), (0,1) of the plane, one layer, refined `r`
/// times per unit (r x r cells per unit square, r layers in z; cells of size 1).
HexMesh l_shape(int r);

/// Fig. 11a: a 2x1x1 grid of [0,2]x[0,1]x[0,1] whose middle nodes are moved so that the
/// node (1,-.5,2) is a 4-valent vertex in 2 hexes: the top becomes two planes z = 1 + x and
/// z = 3 - x meeting along a ridge (1, y, 2), the front two planes y = -x/2 and
/// y = -(2-x)/2 meeting along a vertical ridge x = 1. 8 surfaces: 2 roofs, 2 fronts, back,
/// bottom, left, right.
HexMesh fig11a_vertex_in_two_hexes();

/// Fig. 11b: a 2x2x1 grid of [0,2]x[0,2]x[0,1] whose top centre node is raised to (1,1,2):
/// the 4 top quads tilt 48 degrees from each other and meet at a 4-valent vertex in 4 hexes.
HexMesh fig11b_vertex_in_four_hexes();

/// Fig. 7 right: an inverted T in the plane (4 x 2 unit cells with the middle 2 x 1 on top),
/// refined by 2 (cells i in 0..7, j in 0..3, kept when j < 2 or 2 <= i < 6), one layer.
HexMesh inverted_t();

HexMesh single_hex();           // Fig. 1: one hex, its three sets of parallel edges
HexMesh swept_disc();           // Fig. 2: an O-grid disc swept in 3 layers
HexMesh chord_grid();           // Fig. 3: a 4 x 3 x 3 grid (two chords, their four sheets)
HexMesh capture_one_sheet();    // Fig. 4a: O-grid cylinder: one sheet along the curved surface
HexMesh capture_many_sheets();  // Fig. 4b: mapped cylinder: four sheets share the curved surface
HexMesh self_intersecting();    // Fig. 5: fig5_self_intersecting()
HexMesh level1_three_surfaces();  // Fig. 6b: a padding sheet around three sides of a block
HexMesh level2_one_surface();   // Fig. 7 left: l_shape(2): the inner wall, continued inside
HexMesh level2_two_surfaces();  // Fig. 7 right: inverted_t(): one sheet under both shoulders
HexMesh level3_two_sheets();    // Fig. 8: two level 3 sheets along a padded (Type 2) edge
HexMesh corner_grid();          // Fig. 10: a 3 x 3 x 3 grid (corner captured by one hex)
HexMesh vertex4_two_hexes();    // Fig. 11a: fig11a_vertex_in_two_hexes() (V4A)
HexMesh vertex4_four_hexes();   // Fig. 11b/c: fig11b_vertex_in_four_hexes() (V4D)
HexMesh curve_type1();          // Fig. 13a: convex corner in one hex (cross-section swept)
HexMesh curve_type2();          // Fig. 13b: swept_pillowed_square(1): corner in two hexes
HexMesh curve_type3();          // Fig. 13c: l_shape(2): concave corner in three hexes

}  // namespace examples
}  // namespace funsheet
