// funsheet model MODEL [--json]: read a polyhedral solid, validate it, print its BRep
// (paper Def. 7): surfaces, curves (ends, surfaces, dihedral, convexity), vertices (input
// index, position, valence, curves in cyclic order), genus.
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/command.hpp"
#include "cli/model_options.hpp"
#include "io/mesh_io.hpp"
#include "model/read_model.hpp"

namespace {

using funsheet::BRep;
using nlohmann::json;

json vec(const funsheet::Vec3& v) { return json::array({v.x, v.y, v.z}); }

// Paper Sect. 3.1 lists vertex types for valences 3 and 4 only.
bool in_paper_table(int valence) { return valence == 3 || valence == 4; }

json curve_ends(const BRep& b, const BRep::Curve& c) {
  if (c.vertices[0] < 0) return nullptr;
  return json::array({c.points.front(), c.points.back()});
}

json to_json(const BRep& b) {
  json j;
  j["source"] = b.source;
  // read_model refuses invalid solids (exit 2), so a printed BRep passed every check
  j["validation"] = "closed, manifold, one component, oriented outward, no degenerate or non-planar face, no self-intersection";
  j["genus"] = b.genus;
  j["counts"] = {{"points", b.points.size()}, {"polygons", b.polygons.size()},
                 {"surfaces", b.surfaces.size()}, {"curves", b.curves.size()},
                 {"vertices", b.vertices.size()}};
  j["surfaces"] = json::array();
  for (std::size_t s = 0; s < b.surfaces.size(); ++s) {
    const auto& S = b.surfaces[s];
    j["surfaces"].push_back({{"id", s}, {"normal", vec(S.normal)}, {"offset", S.offset},
                             {"planar", S.planar}, {"polygons", S.polygons}, {"curves", S.curves}});
  }
  j["curves"] = json::array();
  for (std::size_t c = 0; c < b.curves.size(); ++c) {
    const auto& C = b.curves[c];
    j["curves"].push_back({{"id", c}, {"ends", curve_ends(b, C)}, {"closed", C.vertices[0] < 0},
                           {"points", C.points}, {"surfaces", C.surfaces},
                           {"dihedral_deg", C.dihedral_deg}, {"convex", C.convex}});
  }
  j["vertices"] = json::array();
  json outside = json::array();
  for (std::size_t v = 0; v < b.vertices.size(); ++v) {
    const auto& V = b.vertices[v];
    j["vertices"].push_back({{"id", v}, {"index", V.point}, {"point", vec(b.points[V.point])},
                             {"valence", V.valence()}, {"curves", V.curves},
                             {"in_paper_table", in_paper_table(V.valence())}});
    if (!in_paper_table(V.valence())) outside.push_back(V.point);
  }
  j["outside_paper_table"] = outside;
  if (b.cad) {  // a CAD part: the axial planes its faces were meshed with (docs/models.md)
    j["axial_planes"] = json::array();
    for (const auto& a : b.axial_planes)
      j["axial_planes"].push_back({{"normal", vec(a.normal)}, {"through", vec(a.through[0])}, {"curves", a.curves},
                                   {"points", a.points.size()}});
    if (!b.imprint_problem.empty()) j["imprint_problem"] = b.imprint_problem;
  }
  return j;
}

void print_text(const BRep& b) {
  std::cout << b.source
            << ": valid solid (closed, manifold, one component, oriented outward, no degenerate or "
               "non-planar face, no self-intersection)\n"
            << "genus " << b.genus << "; " << b.surfaces.size() << " surfaces, " << b.curves.size()
            << " curves, " << b.vertices.size() << " vertices (" << b.polygons.size() << " polygons, "
            << b.points.size() << " points)\n";
  std::cout << std::setprecision(6);
  std::cout << "surfaces:\n";
  for (std::size_t s = 0; s < b.surfaces.size(); ++s) {
    const auto& S = b.surfaces[s];
    std::cout << "  S" << s << (S.planar ? " plane" : " curved") << " normal (" << S.normal.x << ", "
              << S.normal.y << ", " << S.normal.z << ") offset " << S.offset << "; polygons";
    for (auto f : S.polygons) std::cout << ' ' << f;
    std::cout << '\n';
  }
  std::cout << "curves (ends are input vertex indices):\n";
  for (std::size_t c = 0; c < b.curves.size(); ++c) {
    const auto& C = b.curves[c];
    std::cout << "  C" << c << ' ';
    if (C.vertices[0] < 0) std::cout << "closed loop through " << C.points.front();
    else std::cout << '[' << C.points.front() << ", " << C.points.back() << ']';
    std::cout << " between S" << C.surfaces[0] << " and S" << C.surfaces[1] << ", dihedral "
              << C.dihedral_deg << (C.convex ? " convex" : " concave") << '\n';
  }
  std::cout << "vertices (index = input vertex index; curves counter-clockwise seen from outside):\n";
  int outside = 0;
  for (const auto& V : b.vertices) {
    const auto& p = b.points[V.point];
    std::cout << "  " << V.point << " (" << p.x << ", " << p.y << ", " << p.z << ") valence "
              << V.valence() << " curves";
    for (int c : V.curves) std::cout << " C" << c;
    if (!in_paper_table(V.valence())) std::cout << "  [outside the paper's table: valence " << V.valence() << ']', ++outside;
    std::cout << '\n';
  }
  if (outside) std::cout << outside << " vertex(es) outside the paper's table (valence not 3 or 4)\n";
  if (!b.axial_planes.empty()) {
    std::cout << "axial planes imprinted on the faces (the facets have edges along their lines):\n";
    for (const auto& a : b.axial_planes) {
      std::cout << "  normal (" << a.normal.x << ", " << a.normal.y << ", " << a.normal.z << ") through ("
                << a.through[0].x << ", " << a.through[0].y << ", " << a.through[0].z << "), circles";
      for (int c : a.curves) std::cout << " C" << c;
      std::cout << ", " << a.points.size() << " points on it\n";
    }
  }
  if (!b.imprint_problem.empty()) std::cout << "axial planes not imprinted: " << b.imprint_problem << '\n';
}

/// The model's polygons as a VTK unstructured grid (cell type 7), cell data "surface".
void write_polygons(const std::string& path, const BRep& b) {
  funsheet::io::atomic_write(path, [&](std::ostream& o) {
    o.precision(17);
    o << "# vtk DataFile Version 3.0\n" << b.source << " (funsheet model)\nASCII\nDATASET UNSTRUCTURED_GRID\n";
    o << "POINTS " << b.points.size() << " double\n";
    for (const auto& p : b.points) o << p.x << " " << p.y << " " << p.z << "\n";
    std::size_t size = 0;
    for (const auto& q : b.polygons) size += q.size() + 1;
    o << "CELLS " << b.polygons.size() << " " << size << "\n";
    for (const auto& q : b.polygons) {
      o << q.size();
      for (auto v : q) o << " " << v;
      o << "\n";
    }
    o << "CELL_TYPES " << b.polygons.size() << "\n";
    for (std::size_t i = 0; i < b.polygons.size(); ++i) o << "7\n";
    o << "CELL_DATA " << b.polygons.size() << "\nSCALARS surface int 1\nLOOKUP_TABLE default\n";
    for (int s : b.polygon_surface) o << s << "\n";
  });
}

funsheet::cli::Command reg{
    "model", "Read and validate a polyhedral model; print its BRep (surfaces, curves, vertices)",
    [](CLI::App& app) {
      auto path = std::make_shared<std::string>();
      auto as_json = std::make_shared<bool>(false);
      auto options = std::make_shared<funsheet::ModelOptions>();
      auto vtk = std::make_shared<std::string>();
      app.add_option("MODEL", *path, "model file (.off .obj .stl .ply, a CAD part .step .stp .iges .igs .brep, or .vtk tet mesh)")
          ->required();
      app.add_flag("--json", *as_json, "print one JSON object");
      app.add_option("--vtk", *vtk, "also write its polygons (a CAD part's faces as meshed) with their surface id, as VTK");
      funsheet::cli::add_model_options(app, *options);
      app.callback([=] {
        if (!vtk->empty() && !vtk->ends_with(".vtk"))
          throw funsheet::Error(*vtk + ": --vtk writes a .vtk file (legacy VTK)");
        BRep b = funsheet::read_model(*path, *options);
        if (!vtk->empty()) write_polygons(*vtk, b);
        if (*as_json) std::cout << to_json(b).dump(2) << '\n';
        else print_text(b);
      });
    }};

}  // namespace
