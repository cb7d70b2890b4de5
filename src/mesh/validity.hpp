#pragma once
// Validity diagnostics: paper Defs. 1-2 made checkable. Combinatorial problems (a repeated
// node, duplicate hexes, a face in 3 hexes, orientation, non-manifold boundary) make the
// mesh unusable for the dual; geometric ones (non-positive corner Jacobian) are reported
// separately since the dual does not depend on them.
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"
#include "mesh/topology.hpp"

namespace funsheet {

enum class Problem {
  RepeatedNode,           // a hex lists a node twice (entity: hex)
  DuplicateHex,           // two hexes on the same 8 nodes (entity: hex, other: hex)
  FaceInThreeHexes,       // a face shared by more than two hexes (entity: face)
  InconsistentOrientation,// two hexes traverse their shared face in the same direction
  NonManifoldBoundaryEdge,// a boundary edge in != 2 boundary quads (entity: edge)
  PinchedBoundaryVertex,  // boundary quads around a node form > 1 fan (entity: node)
  NonPositiveJacobian,    // a corner or centre Jacobian <= 0 (entity: hex) — geometric
};

struct Diagnostic {
  Problem problem;
  Index entity = kNone;  // hex, face, edge or node id, per problem
  Index other = kNone;   // second entity where there is one
  std::string message;   // one line, names the entity
};

const char* to_string(Problem p);
bool is_combinatorial(Problem p);

/// All problems found (combinatorial and geometric), capped at `max_per_kind` per kind.
std::vector<Diagnostic> validate(const HexMesh& mesh, const Topology& topo,
                                 size_t max_per_kind = 100);

/// Mirrored node order (common in writers: gmds' notch_blocks.vtk numbers 4 of its 7 hexes
/// so): a hex whose 8 corner Jacobians are all negative is a positive hex listed in the
/// mirror order. Renumbers every such hex (bottom and top swapped: 4 5 6 7 0 1 2 3) when
/// afterwards no two hexes traverse a shared face in the same direction, and returns them;
/// changes nothing and returns none otherwise (a really tangled mesh keeps its
/// diagnostics). Local faces 4 and 5 of a renumbered hex trade places (0-3 keep theirs).
/// Sheets, chords and fundamentality (Defs. 3-14) do not depend on it.
std::vector<Index> renumber_mirrored_hexes(HexMesh& mesh);

/// Determinant of the corner frame at local corner c of hex h (Verdict's convention; see
/// ref::kJacobianFrame), and at the centre (c = 8: the determinant of the three principal
/// axes over 64, the Jacobian of the trilinear map at the centre, as Verdict's hex_jacobian).
double corner_jacobian(const HexMesh& mesh, Index h, int c);
/// Scaled Jacobian at corner c: the determinant over the product of the 3 edge lengths
/// (for c = 8, of the 3 principal axes). 0 when a length is 0 (Verdict returns DBL_MAX there,
/// which would call a collapsed hex perfect; we call it degenerate).
double corner_scaled_jacobian(const HexMesh& mesh, Index h, int c);
/// Verdict's hex scaled Jacobian: the minimum over the 8 corners and the centre.
double scaled_jacobian(const HexMesh& mesh, Index h);

}  // namespace funsheet
