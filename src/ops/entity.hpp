#pragma once
// The geometric entity of a node as DESIGN §6 represents it, from FaceLabels alone: the set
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

/// Sorted surface labels of the boundary faces at node n.
inline std::vector<int> node_entity(const HexMesh& m, const Topology& t, const FaceLabels& L,
                                    Index n) {
  std::vector<int> s;
  for (Index h : t.node_hexes[n]) {
    int c = static_cast<int>(std::find(m.hexes[h].begin(), m.hexes[h].end(), n) - m.hexes[h].begin());
    for (int lf = 0; lf < 6; ++lf) {
      const auto& fc = ref::kFaces[lf];
      if (std::find(fc.begin(), fc.end(), c) == fc.end()) continue;
      if (t.face_valence[t.hex_faces[h][lf]] == 1 && is_surface_label(L[h][lf]))
        s.push_back(L[h][lf]);
    }
  }
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  return s;
}

}  // namespace funsheet
