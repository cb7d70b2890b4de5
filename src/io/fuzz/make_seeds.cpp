// Writes the seed corpus of the fuzz targets: small meshes in every format and variant the
// writers produce (hex and tet, VTK ASCII and binary with fields, MSH 4.1 and 2.2, Medit;
// hex meshes with and without tags).
// Usage: make_seeds DIR (creates DIR/vtk, DIR/msh, DIR/medit).
#include <filesystem>
#include <iostream>

#include "io/mesh_io.hpp"
#include "io/tags.hpp"

int main(int argc, char** argv) {
  using namespace funsheet;
  if (argc != 2) {
    std::cerr << "usage: make_seeds DIR\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  for (const char* sub : {"vtk", "msh", "medit"}) std::filesystem::create_directories(dir / sub);
  // Two hexes stacked along z, and the unit cube's corner tet with two tagged faces.
  HexMesh hex;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) hex.nodes.push_back({double(i), double(j), 0.5 * k});
  auto n = [](int i, int j, int k) { return Index(4 * k + 2 * j + i); };
  for (int k = 0; k < 2; ++k)
    hex.hexes.push_back({n(0, 0, k), n(1, 0, k), n(1, 1, k), n(0, 1, k), n(0, 0, k + 1), n(1, 0, k + 1),
                         n(1, 1, k + 1), n(0, 1, k + 1)});
  TetMesh tet;
  tet.nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tet.tets = {{0, 1, 2, 3}};
  tet.tagged_triangles = {{0, 2, 1}, {0, 1, 3}};
  tet.triangle_tags = {1, 2};
  io::Fields fields;
  fields.cell = {{"sheet", {0, 1}, 1, true}, {"quality", {0.5, 0.25}, 1, false}};
  fields.point = {{"association", std::vector<double>(24, 1.0), 2, true}};
  auto p = [&](const char* sub, const char* name) { return (dir / sub / name).string(); };
  io::write_hex_mesh(p("vtk", "hex_ascii.vtk"), hex, fields, {false, 41});
  io::write_hex_mesh(p("vtk", "hex_binary.vtk"), hex, fields, {true, 41});
  io::write_tet_mesh(p("vtk", "tet_ascii.vtk"), tet, {}, {false, 41});
  io::write_tet_mesh(p("vtk", "tet_binary.vtk"), tet, {}, {true, 41});
  io::write_hex_mesh(p("msh", "hex41.msh"), hex, {}, {false, 41});
  io::write_hex_mesh(p("msh", "hex22.msh"), hex, {}, {false, 22});
  io::write_tet_mesh(p("msh", "tet41.msh"), tet, {}, {false, 41});
  io::write_tet_mesh(p("msh", "tet22.msh"), tet, {}, {false, 22});
  io::write_hex_mesh(p("medit", "hex.mesh"), hex);
  io::write_tet_mesh(p("medit", "tet.mesh"), tet);
  // With tags (io/tags.hpp): boundary quads labelled by local face, one block per hex.
  FaceLabels labels(hex.hexes.size(), {0, 1, 2, 3, 4, 5});
  const io::MeshTags tags = io::boundary_tags(hex, labels, {0, 1});
  io::write_hex_mesh(p("vtk", "hex_tags.vtk"), hex, {}, {false, 41}, tags);
  io::write_hex_mesh(p("vtk", "hex_tags_binary.vtk"), hex, {}, {true, 41}, tags);
  io::write_hex_mesh(p("msh", "hex_tags41.msh"), hex, {}, {false, 41}, tags);
  io::write_hex_mesh(p("msh", "hex_tags22.msh"), hex, {}, {false, 22}, tags);
  io::write_hex_mesh(p("medit", "hex_tags.mesh"), hex, {}, {}, tags);
  return 0;
}
