#pragma once
// The dual as seen from the primal mesh: primal sheets (paper Def. 3) and primal chords
// (Def. 4), by union-find over edges and over faces of the reference-hex table.
#include <array>
#include <vector>

#include "mesh/hex_mesh.hpp"
#include "mesh/topology.hpp"

namespace funsheet {

struct Sheets {
  /// Sheet id of every edge (the class E_e of Def. 3).
  std::vector<Index> edge_sheet;
  /// hex_sheet[h][g]: the sheet through hex h via its edge group g (g = 0, 1, 2).
  std::vector<std::array<Index, 3>> hex_sheet;
  /// Per sheet: its hexes (each once, ascending), its edges.
  Csr sheet_hexes;
  Csr sheet_edges;
  /// A sheet self-intersects when some hex lies in it through two or three edge groups.
  std::vector<char> self_intersecting;
  /// A sheet self-touches when some node is an end of two or more of its edges (collapsing
  /// its edges would merge > 2 nodes) and it does not self-intersect (a self-intersecting
  /// sheet always has such nodes; it is reported as self-intersecting only).
  std::vector<char> self_touching;
  /// A sheet is closed when none of its edges lies on the boundary (its dual surface has no
  /// border on the domain boundary).
  std::vector<char> closed;

  Index count() const { return sheet_hexes.rows(); }
  /// How many of hex h's three edge groups lie in sheet s (0..3).
  int multiplicity(Index h, Index s) const {
    return (hex_sheet[h][0] == s) + (hex_sheet[h][1] == s) + (hex_sheet[h][2] == s);
  }
};

struct Chords {
  /// Chord id of every face (the class F_f of Def. 4).
  std::vector<Index> face_chord;
  /// hex_chord[h][a]: the chord through hex h via its opposite faces of axis a.
  std::vector<std::array<Index, 3>> hex_chord;
  Csr chord_hexes;
  /// The two sheets whose intersection the chord is (equal for a sheet's self-intersection).
  /// The chord along axis a of hex h lies in the sheets of the two other edge groups.
  std::vector<std::array<Index, 2>> chord_sheets;

  Index count() const { return chord_hexes.rows(); }
};

/// Primal sheets (Def. 3): the edge classes closed under "topologically parallel in a hex".
/// Sheet ids are numbered in order of their smallest edge id, so they are stable for a mesh.
/// Relies on topo.edges being in node-pair order, as build_topology makes them.
Sheets primal_sheets(const HexMesh& mesh, const Topology& topo);

/// Primal chords (Def. 4): the face classes closed under "opposite in a hex".
Chords primal_chords(const HexMesh& mesh, const Topology& topo, const Sheets& sheets);

}  // namespace funsheet
