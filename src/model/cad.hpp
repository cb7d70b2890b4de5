#pragma once
// CAD parts (STEP, IGES, BREP) read through Gmsh's OpenCASCADE kernel (cad_gmsh.cpp, the only
// translation unit that includes gmsh.h).
//
// The BRep (paper Def. 7) is the CAD's: its surfaces are the CAD faces, its curves the chains
// of CAD edges between two of them, its vertices the CAD vertices where three or more faces
// meet. Each face is meshed by Gmsh into triangles (finer where it curves: Gmsh's size from
// curvature), which become funsheet's polygons, tagged by face, so the faceted solid is
// validated like any other model (closed, manifold, oriented, not self-intersecting).
// Rules where the CAD and the paper's model differ:
//  - faces that meet tangentially (the dihedral within CadOptions::tangent_angle_deg of 180°
//    at every sample along their common edges, e.g. a fillet's edges) are one surface: no
//    curve of the paper's model lies between them; unless two faces so joined meet at a sharp
//    edge (a box whose top edges are filleted: its sides, joined through the fillets and the
//    top, meet at the vertical edges): then each of them is a surface of its own;
//  - a CAD vertex where only two faces meet (the seam vertex of a circle) is no vertex: the
//    circle is a closed curve without vertices;
//  - exactly one volume is required; several volumes, a face not on the volume's boundary
//    (non-manifold), or no volume (an open shell, a surface) are one-line errors naming the
//    file.
// The exact geometry stays available (CadGeometry): closest points on a surface's faces and
// on a curve's edges, for smoothing, refinement and the Hausdorff measure.
#include <memory>
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"

namespace funsheet {

struct BRep;
struct ModelOptions;

/// The exact surfaces and curves of a BRep read from a CAD file. Ids are the BRep's.
class CadGeometry {
 public:
  virtual ~CadGeometry() = default;
  /// Closest point of surface s (its CAD faces) to p.
  virtual Vec3 closest_on_surface(int s, const Vec3& p) const = 0;
  /// Closest point of the curve between surfaces a and b (the CAD edges they share) to p;
  /// false when they share no edge.
  virtual bool closest_on_curve(int a, int b, const Vec3& p, Vec3& out) const = 0;
  /// The CAD's kind of each face of surface s ("Plane", "Cylinder", "BSpline surface", ...).
  virtual std::vector<std::string> surface_kinds(int s) const = 0;
  /// Points on surface s itself (within its faces' trimming, not on their facets): about
  /// n x n per face and n + 1 along each of its edges.
  virtual std::vector<Vec3> surface_samples(int s, int n) const = 0;
  /// The CAD face tags of surface s.
  virtual std::vector<int> surface_faces(int s) const = 0;
};

struct CadOptions {
  double tangent_angle_deg = 5;     // faces meeting within this of 180° are one surface
  double elements_per_circle = 16;  // Gmsh's Mesh.MeshSizeFromCurvature
  double max_size_fraction = 0.1;   // Gmsh's Mesh.MeshSizeMax, as a fraction of the bbox diagonal
  /// Gmsh/OpenCASCADE's import and meshing run first in a child process, stopped after this
  /// many seconds (then the part is refused, "stopped after N s"); 0 = no limit.
  double time_limit_s = 300;
};

/// A file's extension without the dot, in lower case ("" when it has none).
std::string lower_extension(const std::string& path);

/// True for .step/.stp/.iges/.igs/.brep (any case).
bool is_cad_path(const std::string& path);

/// Reads a CAD part (see above). Throws Error "<path>: <problem>" on unreadable files and on
/// parts that are not one solid.
BRep read_cad(const std::string& path, const ModelOptions& model_options, const CadOptions& options = {});

}  // namespace funsheet
