// The CGAL part of model validation (kept in this one translation unit: it compiles slowly).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include "model/read_model.hpp"

namespace funsheet::detail {

namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

double cgal_check_solid(const std::vector<Vec3>& points,
                        const std::vector<std::vector<Index>>& polygons,
                        const std::string& source, bool check_self_intersection) {
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vid(points.size());
  std::vector<bool> used(points.size(), false);
  for (const auto& poly : polygons)
    for (Index v : poly) used[v] = true;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (used[i]) vid[i] = mesh.add_vertex(K::Point_3(points[i].x, points[i].y, points[i].z));
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    std::vector<Mesh::Vertex_index> vs;
    for (Index v : polygons[f]) vs.push_back(vid[v]);
    if (mesh.add_face(vs) == Mesh::null_face())
      throw Error(source + ": face " + std::to_string(f) + " cannot be added to a manifold surface");
  }
  if (!PMP::triangulate_faces(mesh))
    throw Error(source + ": a polygon cannot be triangulated (not simple?)");
  // A polygon that is not simple can triangulate into a flat triangle, on which CGAL's
  // self-intersection test has a precondition (it would abort).
  for (Mesh::Face_index f : mesh.faces())
    if (PMP::is_degenerate_triangle_face(f, mesh))
      throw Error(source + ": a polygon triangulates into a flat triangle (it is not simple, or its corners are on one line)");
  try {
    if (check_self_intersection && PMP::does_self_intersect(mesh))
      throw Error(source + ": the surface intersects itself");
    return PMP::volume(mesh);
  } catch (const CGAL::Failure_exception& e) {
    throw Error(source + ": CGAL cannot check the surface (" + e.expression() + ")");
  }
}

}  // namespace funsheet::detail
