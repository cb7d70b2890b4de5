#pragma once
// THex (Carey 2002; paper Sect. 3 step 1): every tet is split into 4 hexes, one per tet
// vertex, with nodes at the tet vertices, the edge midpoints, the face centroids and the
// tet centroid (all shared between neighbouring tets).
//
// Geometric association (Def. 8) is carried topologically as FaceLabels (mesh/labels.hpp):
// - a hex face on a boundary triangle gets the triangle's tag (TetMesh::triangle_tags);
//   untagged boundary triangles get ThexOptions::default_boundary_label (0 by default);
// - a hex face on an interior tagged triangle (an internal facet, e.g. a TetGen facet
//   marker of a cut polygon) gets the cut label t if t >= kCutLabelBase, else
//   kCutLabelBase + t, stored on both hexes at that face.
//
// Orientation: a negatively oriented tet is re-oriented (two vertices swapped) before it is
// split, so every hex is positively oriented; a tet of zero volume or with a repeated or
// out-of-range vertex is refused with an Error.
#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"

namespace funsheet {

struct ThexOptions {
  int default_boundary_label = 0;
};

struct ThexResult {
  HexMesh mesh;
  FaceLabels labels;
  /// Node ids: tet vertex v is node v; then one node per tet edge, per tet face, per tet.
  Index first_edge_node = 0, first_face_node = 0, first_tet_node = 0;
  /// hex_vertex[h]: the tet vertex (node id) that hex h is the corner of; hex 4t+i is the
  /// hex of the i-th vertex of tet t.
  std::vector<Index> hex_vertex;
};

ThexResult thex(const TetMesh& tets, const ThexOptions& opt = {});

}  // namespace funsheet
