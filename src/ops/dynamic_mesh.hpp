#pragma once
// A hex mesh under a sequence of sheet extractions (paper Sect. 3 step 5), kept up to date
// locally so that one extraction costs the sheet's neighbourhood, not the mesh:
//  - plain arrays with tombstones: removed hexes stay in `hexes` with hex_alive = 0, merged
//    nodes stay in `nodes` with node_rep pointing to the node they merged into;
//  - node -> alive hexes incidence (faces and edges are found through it: the hexes across a
//    face are the hexes of its first node that hold its 4 nodes as a face);
//  - the primal sheets (Def. 3) as ids per hex and edge group and a hex list per sheet, ids
//    as primal_sheets numbered the mesh it was built from. An extraction never merges or
//    splits sheets (it is refused as MergesSheets), so every other sheet keeps its id and
//    its hexes minus the removed ones;
//  - FaceLabels (the association, Def. 8, docs/operations.md) and the number of boundary faces of
//    each surface label (for SurfaceLost).
// Built once in O(mesh) from a HexMesh; compact() turns it back into one, O(mesh) once.
// extract_sheet(DynamicHexMesh&, ...) (ops/extract.hpp) is the operation on it.
#include <array>
#include <unordered_map>
#include <vector>

#include "dual/sheets.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"
#include "mesh/topology.hpp"

namespace funsheet {

struct DynamicHexMesh {
  std::vector<Vec3> nodes;
  std::vector<Index> node_rep;  // n itself while alive, else the node n merged into
  std::vector<Hex> hexes;
  std::vector<char> hex_alive;
  FaceLabels labels;
  std::vector<std::vector<Index>> node_hexes;   // alive hexes at each node, each once
  std::vector<std::array<Index, 3>> hex_sheet;  // hex_sheet[h][g]: sheet via edge group g
  std::vector<std::vector<Index>> sheet_hexes;  // alive hexes of each sheet, each once
  /// sheet_pos[h][g]: where h sits in sheet_hexes[hex_sheet[h][g]] (kept for the first g of
  /// each distinct sheet of h), for O(1) removal.
  std::vector<std::array<Index, 3>> sheet_pos;
  std::unordered_map<int, Index> surface_faces;  // boundary faces per surface label
  Index live_hexes = 0;
  Index live_sheets = 0;

  Index num_sheet_ids() const { return static_cast<Index>(sheet_hexes.size()); }
  bool sheet_alive(Index s) const {
    return s >= 0 && s < num_sheet_ids() && !sheet_hexes[s].empty();
  }
  /// Hexes holding local face f of hex h (h included): 1 on the boundary, 2 inside.
  Index face_valence(Index h, int f) const;
  /// The other hex at local face f of h and its local face there ({kNone, -1} on the
  /// boundary).
  HexFace across(Index h, int f) const;
  bool boundary_face(Index h, int f) const { return across(h, f).hex == kNone; }
  /// The node that n is now (following merges).
  Index current(Index n) const;
};

/// The dynamic mesh of (mesh, labels), with its topology and sheets built here or given.
DynamicHexMesh make_dynamic(const HexMesh& mesh, const FaceLabels& labels);
DynamicHexMesh make_dynamic(const HexMesh& mesh, const FaceLabels& labels, const Topology& topo,
                            const Sheets& sheets);

/// The plain mesh: alive nodes and hexes in their order (as extract_sheet on a HexMesh
/// compacts them), with their labels. node_map: old node -> new node (merged nodes map to
/// the node they merged into); hex_map: old hex -> new hex or kNone.
HexMesh compact(const DynamicHexMesh& d, FaceLabels* labels = nullptr,
                std::vector<Index>* node_map = nullptr, std::vector<Index>* hex_map = nullptr);

}  // namespace funsheet
