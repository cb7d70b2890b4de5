#pragma once
// The validity rules of sheet extraction, written once for its three users: the incremental
// and the global path of extract_sheet (ops/extract.hpp) and the quotient of a set of sheets
// (ops/extract_sheets.hpp). Paper Sect. 3 step 5; the result must be a hex mesh (Defs. 1-2)
// whose other sheets (Def. 3) survive unchanged; the geometric rules are those of
// docs/operations.md.
#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "dual/sheets.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"
#include "ops/extract.hpp"

namespace funsheet::extract_rules {

// ---- Geometric entities (ops/entity.hpp: a node's sorted set of surface labels).

/// "the volume", "surface 3", "curve of surfaces 1,2", "vertex of surfaces 0,1,2".
std::string entity_text(const std::vector<int>& entity);
/// a ⊆ b (both sorted): entity b lies in the closure of entity a.
bool subset(const std::vector<int>& a, const std::vector<int>& b);
/// Three or more surfaces: a model vertex.
inline bool is_vertex(const std::vector<int>& entity) { return entity.size() >= 3; }
/// Two nodes may be merged iff one entity lies in the closure of the other and they are not
/// both model vertices (else IncompatibleEntities).
bool may_merge(const std::vector<int>& a, const std::vector<int>& b);

// ---- One collapsed hex (faces 2g and 2g+1 across its sheet's direction g).

/// A hex whose two faces across the sheet are both on the boundary: collapsing it would
/// flatten a one-hex-thick part (CollapsesThinPart). `act` is "collapse" or "contraction".
std::string thin_part_message(Index hex, const std::string& sheet, const char* act);
/// The label the two glued faces carry on: the boundary face's when exactly one is on the
/// boundary, else the first that has one.
int glued_label(int label_a, bool a_on_boundary, int label_b, bool b_on_boundary);

// ---- The result as a hex mesh.

/// Boundary faces keyed by their 4 nodes after the merge (sorted), with their hex.
using KeyedFaces = std::vector<std::pair<std::array<Index, 4>, Index>>;
/// Boundary faces that would become one face (GluesBoundary): sorts `faces` and returns each
/// i whose face has the key of face i - 1, at most `cap`.
std::vector<size_t> glued_boundary_faces(KeyedFaces& faces, size_t cap);
/// The refusal a combinatorial problem of the result gives.
ExtractRefusal refusal_for(Problem p);
/// The combinatorial problems of the result (at most `cap` a kind), by the priority every
/// path uses: repeated nodes, duplicate hexes, the rest (faces, orientation, boundary).
std::vector<Diagnostic> combinatorial_problems(const HexMesh& result, const Topology& t2, size_t cap);
/// Result hex -> input hex (kNone for none) from input hex -> result hex.
std::vector<Index> inverse_hex_map(const std::vector<Index>& hex_map, Index result_hexes);
/// The interior edges of the result in fewer than 3 hexes that the input did not have
/// (input_had_low_valence_edge), ascending, at most `cap` (LowValenceEdge).
std::vector<Index> new_low_valence_edges(const Topology& t, const Topology& t2,
                                         const std::vector<Index>& input_hex, size_t cap);

// ---- The other sheets (Def. 3) through the surviving hexes, whose local edge groups are
// unchanged: each result sheet must come from one input sheet, and every input sheet not
// extracted must survive as one sheet.

struct SheetFates {
  /// A result sheet from two input sheets (`earlier` first found at `first_hex`, `sheet` at
  /// `hex`), or an input sheet `sheet` in two result sheets (found at `hex`).
  struct Change {
    bool split;
    Index sheet, earlier, first_hex, hex;
  };
  std::vector<Change> changes;  // merges and splits, in the order the hexes find them
  std::vector<Index> vanished;  // not extracted, yet no hex survives
};
/// At most `cap` of each kind; `extracted[o]` for the input sheets being extracted.
SheetFates sheet_fates(const Sheets& S, const Sheets& S2, const std::vector<Index>& hex_map,
                       const std::vector<char>& extracted, size_t cap);

// ---- Surfaces.

/// Surface label -> the hexes with a boundary face on it.
std::map<int, std::vector<Index>> boundary_surfaces(const Topology& t, const FaceLabels& labels);
/// The surface labels of the input boundary with no face left on the result's boundary
/// (SurfaceLost), ascending, each with its input hexes.
std::map<int, std::vector<Index>> lost_surfaces(const Topology& t, const FaceLabels& labels, const Topology& t2,
                                                const FaceLabels& result_labels);

}  // namespace funsheet::extract_rules
