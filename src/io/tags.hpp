#pragma once
// What a hex mesh file carries for a solver besides its hexes (docs/formats.md): the
// boundary quads tagged by the model surface they discretize (paper Def. 8: the geometric
// association, carried as face labels, mesh/labels.hpp), the block each hex belongs to, and
// named node sets (Exodus II only: one per model curve and vertex).
//
// File conventions (every writer, docs/formats.md): model surface s (its id in `funsheet
// model`, 0-based) is tag s + 1 in MSH, Medit and Exodus, named "surface_s"; block b is tag
// b + 1, named "block_b". VTK holds the 0-based ids themselves in the cell arrays
// "surface_tag" (on the quads; -1 on hexes) and "block_id" (on the hexes; -1 on quads).
#include <array>
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"

namespace funsheet::io {

struct BoundaryQuad {
  Index hex = kNone;               // the hex it bounds
  int face = 0;                    // its local face there (ref::kFaces)
  std::array<Index, 4> nodes{};    // outward (counter-clockwise seen from outside)
  int surface = 0;                 // model surface id, >= 0
};

struct NodeSet {
  std::string name;                // e.g. "curve_3", "vertex_0"
  std::vector<Index> nodes;        // sorted, distinct
};

struct MeshTags {
  std::vector<BoundaryQuad> quads;  // the boundary faces that carry a model surface label
  std::vector<int> block;           // per hex: its block id (>= 0); empty: every hex block 0
  std::vector<NodeSet> node_sets;   // written to Exodus only
  bool empty() const { return quads.empty() && block.empty() && node_sets.empty(); }
};

/// The boundary faces of `mesh` (in exactly one hex) whose label is a model surface
/// (0 <= label < kCutLabelBase), in hex then local-face order, and `block` as given. Throws
/// Error when `labels` or `block` does not have one entry per hex or a block id is negative.
MeshTags boundary_tags(const HexMesh& mesh, const FaceLabels& labels, std::vector<int> block);

/// Tagged quads read from a file as MeshTags quads: each matched (in any rotation or
/// direction) to the boundary face of `mesh` with the same nodes. A quad that is not a
/// boundary face is counted in *unmatched and left out, or, when `unmatched` is null, an
/// Error naming `path`; so is a negative surface.
MeshTags tags_from_quads(const HexMesh& mesh, const std::vector<std::array<Index, 4>>& quads,
                         const std::vector<int>& surface, const std::string& path,
                         size_t* unmatched = nullptr);

/// The face labels the tags' quads give (their surface on their hex's face), kNoLabel on
/// every other face.
FaceLabels labels_from_tags(const HexMesh& mesh, const MeshTags& tags);

/// The distinct block ids (sorted), {0} when `tags.block` is empty.
std::vector<int> block_ids(const MeshTags& tags, size_t num_hexes);
/// The distinct surface ids of the quads (sorted).
std::vector<int> surface_ids(const MeshTags& tags);

}  // namespace funsheet::io
