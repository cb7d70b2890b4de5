#pragma once
// The geometric entity of each node, derived topologically from the face labels (docs/operations.md:
// "a node's entity is the set of model surfaces of its boundary faces"): no surface = the
// volume, one = that surface, two = the curve where they meet, three or more = a vertex.
// Smoothing moves nodes within their entity (vertices fixed, curve nodes along the curve,
// surface nodes on the surface).
#include <vector>

#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"
#include "mesh/topology.hpp"

namespace funsheet {

/// Per node, the sorted distinct surface labels (0 <= label < kCutLabelBase) of its boundary
/// faces. Throws Error naming the face when a boundary face carries no surface label.
std::vector<std::vector<int>> node_surface_labels(const HexMesh& mesh, const Topology& topo,
                                                  const FaceLabels& labels);

/// Entity dimension from a node's surface labels: 3 volume, 2 surface, 1 curve, 0 vertex.
inline int entity_dimension(const std::vector<int>& surfaces) {
  return surfaces.size() >= 3 ? 0 : 3 - static_cast<int>(surfaces.size());
}

/// Labels for a mesh without any: boundary quads grouped into surfaces by flooding across
/// boundary edges where the two quads' normals differ by less than `feature_angle_deg`
/// (ids 0, 1, ... in order of the smallest face); interior faces kNoLabel.
FaceLabels labels_by_feature_angle(const HexMesh& mesh, const Topology& topo,
                                   double feature_angle_deg = 30.0);

/// Label of face (h, local face) as carried in `labels` (kNoLabel when labels is empty).
inline int face_label(const FaceLabels& labels, Index h, int local) {
  return labels.empty() ? kNoLabel : labels[h][local];
}

}  // namespace funsheet
