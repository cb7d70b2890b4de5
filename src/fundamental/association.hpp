#pragma once
// Geometric association (paper Def. 8) of a hex mesh with a geometric model (Def. 7): which
// boundary faces discretize which surface, which edges which curve, which nodes which vertex.
// Ids of faces/edges are those of the Topology the association was built on.
#include <array>
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"
#include "mesh/topology.hpp"

namespace funsheet {

struct BRep;

struct Association {
  int num_surfaces = 0;
  std::vector<std::array<int, 2>> curve_surfaces;  // per curve, its two adjacent surfaces
  int num_vertices = 0;
  std::vector<int> face_surface;  // per face: surface id, or -1 (interior / unassociated)
  std::vector<int> edge_curve;    // per edge: curve id, or -1
  std::vector<int> node_vertex;   // per node: vertex id, or -1
  /// Boundary faces that no surface took (model association only; a Def. 8 failure).
  std::vector<Index> unassociated_faces;
  /// Non-fatal findings, one line each (e.g. a model surface with no mesh face).
  std::vector<std::string> warnings;

  int num_curves() const { return static_cast<int>(curve_surfaces.size()); }
};

/// Default feature angle (degrees) for inferring surfaces from a mesh's boundary: two
/// boundary quads sharing an edge lie on one surface when their normals differ by less.
inline constexpr double kDefaultFeatureAngle = 30.0;

/// (a) From the boundary alone: quads grouped into surfaces by the feature angle, curves
/// where two surfaces meet, vertices where >= 3 surfaces or curve ends meet.
Association infer_association(const HexMesh& mesh, const Topology& topo,
                              double feature_angle_deg = kDefaultFeatureAngle);

/// From surface labels carried by operations (mesh/labels.hpp): boundary faces keep their
/// label as surface; curves and vertices derived as in infer_association.
Association association_from_labels(const HexMesh& mesh, const Topology& topo,
                                    const FaceLabels& labels);

/// (b) From a polyhedral model: faces, edges, nodes associated with the model entity they
/// lie on within `tolerance` (absolute; <= 0 picks 1e-3 of the model's bounding box).
Association associate_with_model(const HexMesh& mesh, const Topology& topo,
                                 const BRep& model, double tolerance = 0);

/// The curves and vertices implied by a surface id per face (shared by the constructions
/// above): a curve is a maximal chain of boundary edges whose two boundary quads lie on
/// two different surfaces, split at vertices; a vertex is a node where >= 3 surfaces meet,
/// or where curve edges end or branch. Closed curves without vertices are allowed.
Association derive_curves_and_vertices(const HexMesh& mesh, const Topology& topo,
                                       std::vector<int> face_surface, int num_surfaces);

/// The geometric entity a node lies on: dim 0 (vertex), 1 (curve), 2 (surface), 3 (the
/// volume), and its id (-1 for the volume). Used for VTK point data.
struct NodeEntity {
  int dim = 3;
  int id = -1;
};
std::vector<NodeEntity> node_entities(const HexMesh& mesh, const Topology& topo,
                                      const Association& assoc);

/// Outward unit normal of face f (from its node order; bilinear quad: diagonals' cross).
Vec3 face_normal(const HexMesh& mesh, const Topology& topo, Index f);

}  // namespace funsheet
