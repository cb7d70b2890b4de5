#pragma once
// The part of Gmsh's C API that funsheet uses (model/cad_gmsh.cpp), with std::vector results
// and errors as exceptions.
//
// Gmsh is loaded at run time (dlopen, RTLD_LOCAL), not linked: libgmsh 4.8 carries its own
// copy of TetGen's classes (tetgenmesh::...) with default visibility, and linked into one
// process with Debian's libtet, libtet's calls bind to Gmsh's copy and TetGen crashes. Loaded
// locally, Gmsh's symbols stay out of the global scope, so libtet binds to its own. (Gmsh may
// then bind to libtet's copy, but funsheet only imports CAD, meshes surfaces and queries
// geometry: Gmsh's TetGen is never run. RTLD_DEEPBIND would avoid that too, but then
// OpenCASCADE writes to a std::cout that the executable's copy relocation left unconstructed,
// and crashes at exit.)
#include <array>
#include <string>
#include <utility>
#include <vector>

namespace funsheet::gmsh_c {

using DimTags = std::vector<std::pair<int, int>>;

/// Loads Gmsh (once) and initializes it without terminal output. Throws Error when the
/// library cannot be loaded.
void ensure_loaded();

void set_number(const std::string& option, double value);
void model_add(const std::string& name);
void model_set_current(const std::string& name);
void model_remove();
DimTags occ_import_shapes(const std::string& path, bool highest_dim_only);
void occ_synchronize();
void occ_remove(const DimTags& dim_tags, bool recursive);
/// A planar face bounded by the polygon through `corners` (x, y, z); its tag.
int occ_add_plane_polygon(const std::vector<std::array<double, 3>>& corners);
/// Boolean fragment (objects and tools removed); `children[i]`: what the i-th object, then
/// the i-th tool, became.
DimTags occ_fragment(const DimTags& objects, const DimTags& tools, std::vector<DimTags>& children);
DimTags get_entities(int dim);
DimTags get_boundary(const DimTags& dim_tags, bool combined, bool oriented, bool recursive);
std::vector<double> get_bounding_box(int dim, int tag);  // xmin, ymin, zmin, xmax, ymax, zmax
void mesh_generate(int dim);
void get_nodes(std::vector<std::size_t>& tags, std::vector<double>& coords, int dim, int tag,
               bool include_boundary);
void get_elements_by_type(int type, int tag, std::vector<std::size_t>& elements,
                          std::vector<std::size_t>& nodes);
void get_adjacencies(int dim, int tag, std::vector<int>& upward, std::vector<int>& downward);
void get_parametrization_bounds(int dim, int tag, std::vector<double>& lo, std::vector<double>& hi);
std::vector<double> reparametrize_on_surface(int dim, int tag, const std::vector<double>& t, int surface);
std::vector<double> get_normal(int surface, const std::vector<double>& uv);
/// Points (x, y, z triplets) of entity (dim, tag) at parametric coordinates.
std::vector<double> get_value(int dim, int tag, const std::vector<double>& params);
/// Closest points of entity (dim, tag) to the points `xyz` (x, y, z triplets).
std::vector<double> get_closest_point(int dim, int tag, const std::vector<double>& xyz);
/// How many of the parametric points (u, v pairs for a face) lie inside the entity (a face:
/// within its trimming).
int is_inside(int dim, int tag, const std::vector<double>& params);
std::string get_type(int dim, int tag);

}  // namespace funsheet::gmsh_c
