#pragma once
// Mesh surfaces and mesh lines (paper Defs. 5-6): a set of pairwise adjacent faces forming a
// 2-manifold; a set of pairwise adjacent edges forming a 1-manifold. "Pairwise adjacent" is
// read as connected through shared edges (faces) or shared nodes (edges).
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"
#include "mesh/topology.hpp"

namespace funsheet {

struct ManifoldCheck {
  bool ok = false;
  std::string reason;  // why not, naming the face/edge/node; empty when ok
};

/// Def. 5: `faces` (face ids of topo) is non-empty, edge-connected, every edge is in at most
/// two of its faces, and around every node its faces form one fan (no pinched node).
ManifoldCheck check_mesh_surface(const Topology& topo, const std::vector<Index>& faces);

/// Def. 6: `edges` is non-empty, node-connected, and every node is in at most two of them.
ManifoldCheck check_mesh_line(const Topology& topo, const std::vector<Index>& edges);

/// The faces of a surface / edges of a curve of an association, ready for the checks above.
struct Association;
std::vector<Index> surface_faces(const Association& assoc, int surface);
std::vector<Index> curve_edges(const Association& assoc, int curve);

}  // namespace funsheet
