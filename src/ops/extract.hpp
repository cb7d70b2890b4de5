#pragma once
// Sheet extraction / collapse (Borden, Benzley & Shepherd 2002; paper Sect. 3 step 5):
// every edge of the sheet's class (Def. 3) is collapsed, its two ends merged; the sheet's
// hexes disappear and the two faces of each (opposite across the collapsed direction) are
// glued into one.
//
// Geometric association is read from FaceLabels only (docs/operations.md): a node's entity is the set
// of surface labels (0 <= label < kCutLabelBase) of its boundary faces: none = volume,
// one = surface, two = curve, three or more = vertex. Two ends may merge iff one set
// contains the other, and not two nodes on model vertices (both sets of size >= 3). The merged
// node keeps the id and position of the end with the larger set (the lower-dimensional
// entity); the midpoint when the sets are equal. The labels of a collapsed hex's two glued
// faces are carried to the face they merge into (the boundary face's label when one of them
// is on the boundary, else the first that has one).
//
// Transactional: a refused extraction leaves mesh and labels untouched.
//
// Two paths with the same verdicts (the properties check they agree, reason for reason):
//  - incremental (the default): on a DynamicHexMesh (ops/dynamic_mesh.hpp), validation
//    first on the sheet's neighbourhood (the surviving hexes at its nodes), then the
//    collapse applied in place; cost proportional to the sheet and its neighbourhood.
//    extract_sheet on a HexMesh builds one, extracts and compacts (O(mesh) once); for a
//    sequence of extractions build it once (make_dynamic) and compact at the end;
//  - global (verify_globally): the result built in full, its topology and sheets rebuilt
//    and validated as a whole (O(mesh)).
#include <functional>
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"
#include "dual/sheets.hpp"
#include "mesh/labels.hpp"
#include "mesh/topology.hpp"
#include "ops/dynamic_mesh.hpp"

namespace funsheet {

enum class ExtractRefusal {
  None = 0,
  NoSuchSheet,           // sheet id out of range
  Protected,             // the caller protects this sheet (e.g. a fun sheet)
  SelfIntersecting,      // a hex lies in the sheet twice
  SelfTouching,          // a node is an end of two of the sheet's edges
  IncompatibleEntities,  // merged ends lie on non-incident geometric entities
  DegenerateHex,         // a remaining hex would list a node twice
  DuplicateHex,          // two remaining hexes would have the same nodes
  InvalidResult,         // a face in 3 hexes, inconsistent orientation, non-manifold or
                         // pinched boundary
  LowValenceEdge,        // an interior edge in fewer than 3 hexes that the input did not
                         // have (an input doublet's edge left as it was is not refused)
  SurfaceLost,           // a surface label would lose all its faces
  MergesSheets,          // two other sheets would merge into one
  RemovesOtherSheet,     // another sheet lies entirely in this one's hexes and would vanish
  CollapsesThinPart,     // a hex of the sheet has both collapsed faces on the boundary (a
                         // one-hex-thick part would be flattened away)
  GluesBoundary,         // two boundary faces would become one interior face
  EmptyResult,           // no hex would remain
};
const char* to_string(ExtractRefusal r);

/// Whether interior edge e2 of a result (topology t2) was already an interior edge of the
/// input (topology t) in as few hexes: through a hex at e2, input_hex[h2] (kNone for none)
/// and the same local edge. Such an edge (a doublet of the input) is not refused as
/// LowValenceEdge.
bool input_had_low_valence_edge(const Topology& t, const Topology& t2, const std::vector<Index>& input_hex, Index e2);

struct ExtractOptions {
  /// Sheets that must not be extracted (ids as primal_sheets numbers them), and/or a
  /// predicate deciding it.
  std::vector<Index> protected_sheets;
  std::function<bool(Index)> is_protected;
  /// Validate the whole result (rebuilding its topology and sheets) instead of the sheet's
  /// neighbourhood only (HexMesh overloads). Same verdicts, O(mesh); the properties compare
  /// the two.
  bool verify_globally = false;
};

struct ExtractResult {
  ExtractRefusal refusal = ExtractRefusal::None;
  std::string message;
  // HexMesh overloads: the compaction.
  std::vector<Index> node_map;  // old node -> new node (merged ends map to one)
  std::vector<Index> hex_map;   // old hex -> new hex, kNone for removed hexes
  Index removed_hexes = 0;
  // DynamicHexMesh overload (ids of the dynamic mesh): the removed hexes and the merged
  // node pairs (gone, kept).
  std::vector<Index> removed;
  std::vector<std::pair<Index, Index>> merged;
  /// Hexes at the sheet's nodes (the sheet's and the surviving ones around it: what the
  /// incremental path looks at), once the sheet passed the cheap checks; else 0.
  Index neighbourhood_hexes = 0;
  bool ok() const { return refusal == ExtractRefusal::None; }
};

/// Extracts sheet `sheet` (primal_sheets id of the current mesh).
ExtractResult extract_sheet(HexMesh& mesh, FaceLabels& labels, Index sheet,
                            const ExtractOptions& opt = {});

/// The same with the mesh's topology and sheets already built by the caller (they are not
/// updated: rebuild them for the new mesh).
ExtractResult extract_sheet(HexMesh& mesh, FaceLabels& labels, const Topology& topo,
                            const Sheets& sheets, Index sheet, const ExtractOptions& opt = {});

/// Extracts sheet `sheet` (id of the dynamic mesh: primal_sheets' id in the mesh it was
/// built from) in place, touching only the sheet's hexes and the hexes at its nodes. Every
/// other sheet keeps its id and its hexes minus the removed ones. verify_globally is
/// ignored here (use the HexMesh overloads for the global reference).
ExtractResult extract_sheet(DynamicHexMesh& mesh, Index sheet, const ExtractOptions& opt = {});

}  // namespace funsheet
