#pragma once
// Extraction of a SET of sheets at once (paper Sect. 3 step 5: "extract every other sheet").
//
// Extracting one sheet collapses every edge of its class (Def. 3); extracting a set collapses
// the edges of all its sheets. The result is the quotient of the mesh by those edges, and it
// does not depend on any order:
//  - a node class is a connected component of the set's edges (union-find);
//  - a hex survives iff none of its three sheets is in the set; its nodes become classes;
//  - faces that become one face after the contraction are one face of the result, and carry
//    the label of the boundary face among them if there is one, else the first label any of
//    them has (face id order): surface labels and cut labels are carried (mesh/labels.hpp);
//  - a class's geometric entity is the largest label set of its nodes (ops/entity.hpp): a
//    class whose nodes' sets are not all contained in one of them, or with two nodes on model
//    vertices, joins entities that are not incident (incompatible_entities); the merged node
//    goes on the class's lowest-dimensional entity: the mean of the nodes that lie on it,
//    moved by ContractOptions::place (e.g. projected onto the model's curve or surface).
// A sequence of single extractions (ops/extract.hpp) that succeeds gives the same hexes (up
// to node renaming) and the same labels; but it asks every intermediate mesh to be valid,
// which the quotient does not (the properties in properties/ compare the two).
//
// contract_sheets builds the quotient of any set (valid or not: Fig. 9's panels);
// extract_sheets validates it once, with the refusal codes of extract_sheet, and reports
// every defect it finds with where it is, so that a caller can decide what to keep.
// Cost: O(mesh log mesh) (one topology and one primal_sheets of the result).
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dual/sheets.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"
#include "mesh/topology.hpp"
#include "ops/extract.hpp"

namespace funsheet {

struct ContractOptions {
  /// Position of a merged node: given the class's entity (sorted surface labels: none =
  /// volume, one = surface, two = curve, three or more = vertex) and the mean position of
  /// its nodes on that entity, the point to use. Unset: the mean.
  std::function<Vec3(const std::vector<int>& entity, const Vec3& mean)> place;
  /// Asked first, with the positions of the class's nodes on its entity: a point for the
  /// merged node, or nothing (then `place`, or the mean). Step 5 puts a node that stands for
  /// a run of nodes round a curve's bend in the bend (ops/bends.hpp).
  std::function<std::optional<Vec3>(const std::vector<int>& entity, std::span<const Vec3> on_entity)> place_run;
};

/// One problem of a quotient, and where it is: the classes (node ids of the quotient's
/// classes, see Quotient::class_of) and input hexes it concerns.
struct QuotientDefect {
  ExtractRefusal code = ExtractRefusal::None;
  std::string message;            // one line
  std::vector<Index> classes;     // class ids (Quotient::class_of values)
  std::vector<Index> hexes;       // input hexes
};

/// The mesh divided by the set's edges.
struct Quotient {
  HexMesh mesh;                   // the surviving hexes on the classes that they use
  FaceLabels labels;
  std::vector<Index> class_of;    // input node -> class id (0 .. classes-1)
  Index classes = 0;
  std::vector<Index> class_node;  // class id -> node of `mesh`, kNone when no hex uses it
  std::vector<Index> node_map;    // input node -> node of `mesh` (kNone: no surviving hex)
  std::vector<Index> hex_map;     // input hex -> hex of `mesh`, kNone for removed hexes
  std::vector<char> removed;      // per input hex: lies in a sheet of the set
  std::vector<char> in_set;       // per input sheet
  Index removed_hexes = 0;
  /// Found while building: incompatible entities (per class) and collapsed thin parts.
  std::vector<QuotientDefect> defects;
};

/// The quotient of (mesh, labels) by the edges of the sheets in `set` (ids of `sheets`,
/// built on `topo`); ids out of range throw Error. Duplicates in `set` are ignored.
Quotient contract_sheets(const HexMesh& mesh, const FaceLabels& labels, const Topology& topo,
                         const Sheets& sheets, std::span<const Index> set,
                         const ContractOptions& opt = {});

struct ExtractSetOptions {
  /// Sheets that must not be in the set (Protected), by id and/or predicate.
  std::vector<Index> protected_sheets;
  std::function<bool(Index)> is_protected;
  ContractOptions contract;
  /// At most this many defects of each kind are listed.
  size_t max_defects_per_kind = 20;
};

struct ExtractSetResult {
  /// The first defect by extract_sheet's priority (incompatible entities, thin part, empty
  /// result, glued boundary, degenerate, duplicate, invalid, low valence, sheets merging or
  /// vanishing, surfaces lost); None when the quotient is a valid hex mesh.
  ExtractRefusal refusal = ExtractRefusal::None;
  std::string message;
  std::vector<QuotientDefect> defects;  // all found, by priority
  Quotient quotient;                    // kept either way (mesh and labels moved out on success)
  bool ok() const { return refusal == ExtractRefusal::None; }
};

/// The problems of a quotient as a hex mesh, by extract_sheet's priority: its own defects,
/// then glued boundary faces, validity, interior edges in < 3 hexes, the sheets of the
/// result (each from one input sheet not in the set; every such sheet surviving), and the
/// surface labels of the input boundary that lost every face.
std::vector<QuotientDefect> quotient_defects(const HexMesh& mesh, const FaceLabels& labels,
                                             const Topology& topo, const Sheets& sheets,
                                             const Quotient& q, size_t max_per_kind = 20);

/// Extracts every sheet of `set` at once. On success, mesh and labels become the quotient
/// (result.quotient keeps the maps); when refused, they are untouched and the result lists
/// the defects (NoSuchSheet and Protected are checked first, without building anything).
ExtractSetResult extract_sheets(HexMesh& mesh, FaceLabels& labels, const Topology& topo,
                                const Sheets& sheets, std::span<const Index> set,
                                const ExtractSetOptions& opt = {});
/// The same, building the topology and sheets.
ExtractSetResult extract_sheets(HexMesh& mesh, FaceLabels& labels, std::span<const Index> set,
                                const ExtractSetOptions& opt = {});

}  // namespace funsheet
