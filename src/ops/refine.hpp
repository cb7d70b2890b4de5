#pragma once
// Refinement (paper step 6: "refine each block to the desired density"). A block-structured
// mesh is refined sheet by sheet: every primal sheet (Def. 3) of the block mesh gets its own
// number of divisions, so a hex is split into d0 x d1 x d2 hexes along its three edge groups,
// and a face shared by two hexes is split alike in both (it lies in the same two sheets):
// the refinement conforms (the nodes on a shared edge or face are created once) and keeps
// orientation. Every sheet of the input becomes d parallel sheets, so what a sheet captured
// is captured by the outermost copy. Uniform refinement (k x k x k) is the case of equal
// counts.
//
// refine() places the new nodes by each hex's trilinear map; place_on_model() then moves them
// onto the model's curved curves and surfaces by transfinite interpolation, block by block.
#include <array>
#include <set>
#include <vector>

#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"

namespace funsheet {

class Projector;
struct Sheets;

struct Refined {
  HexMesh mesh;
  FaceLabels labels;  // each sub-face inherits its parent face's label; new inner faces none
  /// parent[h] = the input hex that sub-hex h came from. The sub-hexes of input hex p are
  /// contiguous, ordered by (l, j, i) (i fastest) along its edge groups x, y, z.
  std::vector<Index> parent;
};

/// Per hex, its number of divisions along edge groups 0, 1, 2 (reference x, y, z).
using Divisions = std::vector<std::array<int, 3>>;

/// Splits every hex into k^3 (1 <= k <= 64). `labels` may be empty (then none are carried) or
/// have one entry per hex. Throws Error when k is out of range or the labels do not match.
Refined refine(const HexMesh& mesh, const FaceLabels& labels, int k);

/// Splits hex h into d[h][0] x d[h][1] x d[h][2] hexes (each count 1..64). The counts must
/// agree across shared faces and edges (as those of divisions_from_sheets do); Throws Error
/// when a count is out of range or the sizes do not match.
Refined refine(const HexMesh& mesh, const FaceLabels& labels, const Divisions& d);

/// The divisions of every hex from one count per primal sheet: hex h is split along edge
/// group g into sheet_count[sheets.hex_sheet[h][g]].
Divisions divisions_from_sheets(const Sheets& sheets, const std::vector<int>& sheet_count);

/// Moves the nodes of `r` (refine(blocks, labels, d)) onto the model, block by block, as a
/// block-structured mesher does: the nodes on a block edge that lies on a curve (two surface
/// labels) or across a surface (one) are spread at equal arc length along its projection; the
/// nodes on a block face by transfinite (Coons) interpolation of its four edges, then
/// projected onto its surface; the nodes inside a block by transfinite interpolation of its
/// six faces. A block edge that runs beside a surface (a layer's far side along a curved wall)
/// follows it at the blended offsets of its ends (and, on a surface of its own, is then
/// projected onto that); other edges in the volume stay straight. Block corners do not move. A
/// node's entity is that of its boundary faces' surface labels (node_entities.hpp); entities
/// the targets do not have are left as interpolated.
/// An edge on the model spreads its nodes at equal measure: arc length plus as much again for
/// its turning where it bends (a fillet between flats gets its share of the nodes); an edge
/// turning less than 10 degrees (in the volume, on a plane, along a straight curve) spreads
/// them as the edges opposite it across its block faces do, so a face's Coons patch does not
/// slant its rows between a fillet's edge and a straight one. `graded`: block edges (corner
/// nodes ascending) whose turning's share grows with the turning instead (full at 90 degrees)
/// and whose steps are none below a quarter of an equal one (a projection that kinks does not
/// stack nodes there).
/// `straight`: block edges (their two corner nodes, ascending) kept on their chord (or its
/// projection) even where they run beside a surface. Returns the block edges it bent along
/// a surface they run beside, ascending.
std::vector<std::array<Index, 2>> place_on_model(Refined& r, const HexMesh& blocks, const Divisions& d,
                                                 const Projector& targets,
                                                 const std::set<std::array<Index, 2>>& straight = {},
                                                 const std::set<std::array<Index, 2>>& graded = {});

}  // namespace funsheet
