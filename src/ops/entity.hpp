#pragma once
// The geometric entity of a node as docs/operations.md describes it, from FaceLabels alone: the set
// of surface labels (0 <= label < kCutLabelBase) of its boundary faces. None = volume, one =
// surface, two = curve, three or more = vertex; entity a lies in the closure of b iff
// b's set is a subset of a's set.
#include <algorithm>
#include <vector>

#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"
#include "mesh/reference_hex.hpp"
#include "mesh/topology.hpp"

namespace funsheet {

inline bool is_surface_label(int l) { return l >= 0 && l < kCutLabelBase; }

/// Sorted surface labels of the boundary faces at node n, for any mesh storage: `hexes` (node
/// lists in VTK order), `at_n` (the hexes at n), `labels` (per hex, per local face) and
/// `is_boundary(h, local_face)`.
template <class Hexes, class HexesAtNode, class Labels, class IsBoundary>
std::vector<int> boundary_labels_at(const Hexes& hexes, const HexesAtNode& at_n, const Labels& labels, Index n,
                                    IsBoundary&& is_boundary) {
  std::vector<int> s;
  for (Index h : at_n) {
    int c = static_cast<int>(std::find(hexes[h].begin(), hexes[h].end(), n) - hexes[h].begin());
    for (int lf = 0; lf < 6; ++lf) {
      const auto& fc = ref::kFaces[lf];
      if (std::find(fc.begin(), fc.end(), c) == fc.end()) continue;
      if (is_surface_label(labels[h][lf]) && is_boundary(h, lf)) s.push_back(labels[h][lf]);
    }
  }
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  return s;
}

/// Sorted surface labels of the boundary faces at node n.
inline std::vector<int> node_entity(const HexMesh& m, const Topology& t, const FaceLabels& L, Index n) {
  return boundary_labels_at(m.hexes, t.node_hexes[n], L, n,
                            [&](Index h, int lf) { return t.face_valence[t.hex_faces[h][lf]] == 1; });
}

}  // namespace funsheet
