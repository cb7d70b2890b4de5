#pragma once
// Uniform refinement (paper step 6: each block of the block-structured mesh refined): every
// hex split into k x k x k hexes by its trilinear map, conforming (the nodes on a shared edge
// or face are created once), orientation kept. A grid's sheets are multiplied by k and its
// chords by k^2; every sheet of the input becomes k parallel sheets, so what a sheet captured
// is captured by the outermost copy.
#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"

namespace funsheet {

struct Refined {
  HexMesh mesh;
  FaceLabels labels;  // each sub-face inherits its parent face's label; new inner faces none
  /// parent[h] = the input hex that sub-hex h came from.
  std::vector<Index> parent;
};

/// Splits every hex into k^3 (k >= 1). `labels` may be empty (then none are carried) or
/// have one entry per hex. Throws Error when k < 1 or the labels do not match the mesh.
Refined refine(const HexMesh& mesh, const FaceLabels& labels, int k);

}  // namespace funsheet
