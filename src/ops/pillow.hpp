#pragma once
// Pillowing / sheet insertion (Mitchell & Tautges 1995; paper Sect. 3 step 4).
//
// Input: a quad set F, each quad given from the hex on the chosen side (the "side" hexes
// H_in: for a quad on the mesh boundary, its only hex). F must be a 2-manifold, closed or
// with its whole border on the mesh boundary. Every node n of F is duplicated into n'; n is
// replaced by n' in the hexes around n on the chosen side; one new hex (f, f') is added per
// quad f. Everything is decided by topology, never by geometry: zero-thickness layers do
// not break it.
//
// Labels (docs/operations.md, pillow): the new hex at f takes f's old label on its outer face (f), none on
// its inner face (f') and the side hex loses its label there; a new side face (a,b,b',a')
// takes the label of the surface whose faces met edge (a,b) inside H_in: the boundary
// surface when that face is on the boundary, else the cut label found there. So boundary
// surfaces grow one row at F's border and cut surfaces crossing F stay manifold.
//
// Positions: n' = n + fraction * d, with d the mean of n's edges into H_in that are not
// edges of F (restricted to boundary edges when n' lies on the boundary: border nodes slide
// along the boundary), or the mean of (centroid - n) over the side hexes at n when there is
// no such edge. The fraction is halved (up to 4 times) around nodes of new inverted hexes.
// A twin that lands on a lower-dimensional entity than its node (ops/entity.hpp: a strictly
// larger set of surface labels) stays at the node's position instead (zero thickness there).
#include <span>
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"
#include "mesh/topology.hpp"

namespace funsheet {

/// Why a quad set cannot be pillowed. Each mutation of a valid surface has its own code.
enum class PillowRefusal {
  None = 0,
  EmptySet,            // F has no quad
  BadFace,             // a (hex, local face) out of range
  DuplicateFace,       // a quad listed twice (or from both sides)
  NonManifoldEdge,     // an edge of F in more than 2 quads of F (e.g. a dangling quad)
  PinchedVertex,       // the quads of F at a node form more than one fan
  Hole,                // a border loop of F lies entirely inside the volume
  InteriorFreeBorder,  // F's border leaves the mesh boundary (a border edge inside)
  NotSeparating,       // going around an edge of F on the chosen side meets F from the
                       // other side or the boundary: F does not split its hexes in two
  SideIllDefined,      // the chosen side hexes at a node are not face-connected
  InvalidResult,       // the result is not a valid hex mesh (reported, mesh untouched)
};
const char* to_string(PillowRefusal r);

struct PillowOptions {
  double fraction = 0.3;  // of the local edge length, into the side
};

struct PillowResult {
  PillowRefusal refusal = PillowRefusal::None;
  std::string message;          // one line; empty when accepted
  Index first_new_hex = kNone;  // new hexes are first_new_hex .. first_new_hex + |F| - 1
  Index first_new_node = kNone; // twins are appended from here
  std::vector<Index> twin;      // per old node: its twin, or kNone
  bool ok() const { return refusal == PillowRefusal::None; }
};

/// Validates F (given from its side hexes) without changing anything.
PillowResult check_pillow_set(const HexMesh& mesh, const Topology& topo,
                              std::span<const HexFace> side_faces);

/// Pillows F into its side. Refused: mesh and labels untouched, result says why.
PillowResult pillow(HexMesh& mesh, FaceLabels& labels, std::span<const HexFace> side_faces,
                    const PillowOptions& opt = {});

// ---- Choosing F and its side ----

/// All boundary quads, from their hexes (pillow the whole boundary).
std::vector<HexFace> boundary_quads(const HexMesh& mesh, const Topology& topo);
/// Boundary quads whose label is in `surfaces` (a labelled boundary surface set).
std::vector<HexFace> surface_quads(const HexMesh& mesh, const Topology& topo,
                                   const FaceLabels& labels, std::span<const int> surfaces);

/// Orients a set of faces (face ids of topo): boundary faces from their hex; interior faces
/// from the side propagated across F's edges (around each edge of F on one side) starting
/// at `seed`: the side of the seed face (the lowest face id of F that is interior) is
/// face_hexes[f][side] (side 0 or 1). Where F is not two-sided (non-manifold, pinched), the
/// first side that reaches a face wins; check_pillow_set / pillow then report why.
/// `seeds` (faces of the set seen from a chosen hex) fix the side of their components first.
std::vector<HexFace> orient_faces(const HexMesh& mesh, const Topology& topo,
                                  std::span<const Index> faces, int side = 0,
                                  std::span<const HexFace> seeds = {});

/// A quad set that crosses itself (two of its surfaces through one another, e.g. the planes of
/// two crossing slits continued into the volume) has edges in 4 of its quads, which no pillow
/// takes. Around such an edge, two quads whose sides face into the wedge between them (the walk
/// around the edge from one's side hex reaches the other from its side hex) are kept together,
/// and the other two together: the crossing resolved into two parts that touch along it. The
/// parts (quads joined by edges, at a crossing edge only within its pair; the quads at any
/// other edge, 3 of them too, in one part, which the pillow then refuses), in the order of
/// their first quad; one part, F itself, when no edge has 4 quads or a crossing has no such pair.
/// Each part can then be pillowed in turn, as its own sheet.
std::vector<std::vector<HexFace>> crossing_free_parts(const HexMesh& mesh, const Topology& topo,
                                                      std::span<const HexFace> side_faces);

/// The interior faces carrying a label (a cut surface), and boundary faces with it.
std::vector<Index> labelled_faces(const HexMesh& mesh, const Topology& topo,
                                  const FaceLabels& labels, std::span<const int> wanted);

}  // namespace funsheet
