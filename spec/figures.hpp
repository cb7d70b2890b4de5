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

using funsheet::examples::fig11a_vertex_in_two_hexes;   // Fig. 11a
using funsheet::examples::fig11b_vertex_in_four_hexes;  // Fig. 11b
using funsheet::examples::inverted_t;                   // Fig. 7 right

}  // namespace funsheet::test
