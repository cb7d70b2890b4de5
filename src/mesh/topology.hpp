#pragma once
// Explicit topology of a HexMesh (paper Def. 1: the sets F and E, and the incidences).
// Built in O(n) (per node, a sort of the dozen edges and faces that start there); rebuilt
// after an operation.
#include <array>
#include <span>
#include <vector>

#include "mesh/hex_mesh.hpp"

namespace funsheet {

/// Compressed rows: row i is items[offsets[i] .. offsets[i+1]).
struct Csr {
  std::vector<Index> offsets{0};
  std::vector<Index> items;
  std::span<const Index> operator[](Index i) const {
    return {items.data() + offsets[i], static_cast<size_t>(offsets[i + 1] - offsets[i])};
  }
  Index rows() const { return static_cast<Index>(offsets.size()) - 1; }
};

/// A face seen from one hex: which hex and which local face (0..5).
struct HexFace {
  Index hex = kNone;
  int local = -1;
};

struct Topology {
  /// Unique edges, nodes sorted ascending; in lexicographic order of the node pair.
  std::vector<std::array<Index, 2>> edges;
  /// Unique faces (in lexicographic order of their sorted nodes), with the node order (and so the outward orientation) of the first hex
  /// that has it.
  std::vector<std::array<Index, 4>> faces;
  std::vector<std::array<Index, 12>> hex_edges;  // per hex, local edge -> edge id
  std::vector<std::array<Index, 6>> hex_faces;   // per hex, local face -> face id
  /// Per face, the first two hexes that have it (kNone where absent), and how many have it
  /// (more than 2 is invalid and reported by validate()).
  std::vector<std::array<HexFace, 2>> face_hexes;
  std::vector<Index> face_valence;
  Csr edge_hexes;  // hexes around each edge
  Csr node_hexes;  // hexes at each node
  std::vector<Index> boundary_faces;  // faces in exactly one hex
  std::vector<char> is_boundary_face, is_boundary_edge, is_boundary_node;

  Index num_edges() const { return static_cast<Index>(edges.size()); }
  Index num_faces() const { return static_cast<Index>(faces.size()); }

  /// Hex across face f from h (kNone on the boundary).
  Index neighbour(Index f, Index h) const {
    const auto& fh = face_hexes[f];
    return fh[0].hex == h ? fh[1].hex : fh[0].hex;
  }
  /// Local face index of face f in hex h (-1 if h does not have it).
  int local_face(Index h, Index f) const {
    for (int k = 0; k < 6; ++k)
      if (hex_faces[h][k] == f) return k;
    return -1;
  }
  int local_edge(Index h, Index e) const {
    for (int k = 0; k < 12; ++k)
      if (hex_edges[h][k] == e) return k;
    return -1;
  }
};

/// Builds the topology. Nodes referenced by hexes must be in range (readers check this).
/// with_adjacency = false leaves edge_hexes and node_hexes empty (rows() == 0): the checks
/// (validity, sheets, chords, association, Defs. 9-14) do not read them, and on a large
/// mesh they are 20 ids per hex.
Topology build_topology(const HexMesh& mesh, bool with_adjacency = true);

/// The edge id of node pair (a, b), or kNone: a binary search in `edges` (which
/// build_topology sorts by node pair), O(log E). The mesh is not read.
Index find_edge(const HexMesh& mesh, const Topology& topo, Index a, Index b);

/// Nodes of a face rotated so that the smallest node comes first, keeping the cyclic order.
std::array<Index, 4> canonical_face(std::array<Index, 4> f);

}  // namespace funsheet
