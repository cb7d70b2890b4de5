#pragma once
// Projection targets for smoothing (paper step 6: "smooth, project"): each model surface as a
// triangle set in a CGAL AABB tree, each curve (a pair of surfaces) as a segment set. Built
// either from a BRep (planar polygon surfaces, triangulated; curve polylines) or, without a
// model, from the mesh's own initial boundary (per surface label its quads split into two
// triangles; per label pair the boundary edges between the two surfaces). For a BRep read from
// a CAD file the closest points are those of its exact surfaces and curves (model/cad.hpp);
// the facets then give the normal and tangent there. The CGAL code lives in projection.cpp only.
#include <array>
#include <memory>

#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"
#include "mesh/topology.hpp"

namespace funsheet {

struct BRep;

class Projector {
 public:
  /// Targets = the mesh's boundary as it is now (labels: surface ids on boundary faces).
  static Projector from_mesh(const HexMesh& mesh, const Topology& topo, const FaceLabels& labels);
  /// Targets = the model's surfaces (ids = BRep surface ids) and curves (by surface pair).
  static Projector from_brep(const BRep& model);

  Projector(Projector&&) noexcept;
  Projector& operator=(Projector&&) noexcept;
  ~Projector();

  bool has_surface(int label) const;
  bool has_curve(int a, int b) const;
  /// Closest point of surface `label` to p; `normal` (if given) = unit normal of the
  /// triangle it lies on. Requires has_surface(label).
  Vec3 project_to_surface(int label, const Vec3& p, Vec3* normal = nullptr) const;
  /// Closest point of the curve between surfaces a and b; `tangent` (if given) = unit
  /// direction of the segment it lies on. Requires has_curve(a, b).
  Vec3 project_to_curve(int a, int b, const Vec3& p, Vec3* tangent = nullptr) const;

 private:
  struct Impl;
  explicit Projector(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Triangulation of a simple planar polygon (ear clipping in its plane, `normal` = its
/// orientation): triangles as index triples into `polygon`. Throws Error when the polygon
/// has < 3 points or cannot be triangulated (self-intersecting).
std::vector<std::array<int, 3>> triangulate_polygon(const std::vector<Vec3>& polygon,
                                                    const Vec3& normal);

}  // namespace funsheet
