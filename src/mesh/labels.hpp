#pragma once
// Geometric association carried through operations (paper Def. 8), topologically, as a
// label per hex face: boundary faces carry the id (>= 0) of the model surface they
// discretize; interior faces may carry a cut-surface label (>= kCutLabelBase) so that a
// later pillow finds the quad surface of a level 2/3 fun sheet. kNoLabel elsewhere.
// Both hexes at an interior face carry its label. Curves and vertices are derived from the
// labels (fundamental/association.hpp): never recomputed from node positions.
#include <array>
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"

namespace funsheet {

inline constexpr int kNoLabel = -1;
inline constexpr int kCutLabelBase = 1000000;

/// face_labels[h][local_face]: one row per hex of the mesh they label (require_labels_match).
using FaceLabels = std::vector<std::array<int, 6>>;

/// The one check that labels belong to a mesh (a row per hex): throws Error "`who`: the labels
/// do not match the mesh (N label rows for M hexes)" otherwise.
inline void require_labels_match(const HexMesh& m, const FaceLabels& labels, const std::string& who) {
  if (labels.size() != m.hexes.size())
    throw Error(who + ": the labels do not match the mesh (" + std::to_string(labels.size()) + " label rows for " +
                std::to_string(m.hexes.size()) + " hexes)");
}

inline FaceLabels no_labels(const HexMesh& m) {
  return FaceLabels(m.hexes.size(), {kNoLabel, kNoLabel, kNoLabel, kNoLabel, kNoLabel, kNoLabel});
}

}  // namespace funsheet
