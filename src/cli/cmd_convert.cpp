// funsheet convert IN -o OUT: hex (or, with --tet, tet) mesh format conversion, the formats
// chosen by the extensions (.vtk, .msh, .mesh, .exo). A hex mesh's tags (boundary quads by
// model surface, block ids: io/tags.hpp, docs/formats.md) are carried over. Reader warnings
// go to stderr; on any error nothing is written (io::atomic_write).
#include <iostream>

#include "cli/command.hpp"
#include "io/mesh_io.hpp"

namespace {
struct ConvertArgs {
  std::string in, out;
  bool binary = false, msh22 = false, tet = false;
};

funsheet::cli::Command reg{
    "convert", "Convert a mesh between VTK, Gmsh MSH, Medit and Exodus II formats (by extension)", [](CLI::App& app) {
      auto a = std::make_shared<ConvertArgs>();
      app.add_option("IN", a->in, "input mesh (.vtk, .msh, .mesh, .exo)")->required();
      app.add_option("-o,--output", a->out, "output mesh (.vtk, .msh, .mesh, .exo)")->required();
      app.add_flag("--binary", a->binary, "write binary VTK (big-endian) instead of ASCII");
      app.add_flag("--msh22", a->msh22, "write MSH 2.2 instead of 4.1");
      app.add_flag("--tet", a->tet, "the mesh is tetrahedral (keeps tagged surface triangles)");
      app.callback([a] {
        using namespace funsheet;
        io::Warnings warnings;
        io::WriteOptions opt;
        opt.binary = a->binary;
        opt.msh_version = a->msh22 ? 22 : 41;
        io::format_from_path(a->out);  // fail on a bad output name before reading
        if (a->tet) {
          TetMesh m = io::read_tet_mesh(a->in, &warnings);
          for (const auto& w : warnings) std::cerr << "funsheet: warning: " << w << "\n";
          io::write_tet_mesh(a->out, m, {}, opt);
          std::cerr << a->out << ": " << m.nodes.size() << " nodes, " << m.tets.size() << " tetrahedra, "
                    << m.tagged_triangles.size() << " tagged triangles\n";
        } else {
          io::MeshTags tags;
          HexMesh m = io::read_hex_mesh(a->in, &warnings, nullptr, &tags);
          for (const auto& w : warnings) std::cerr << "funsheet: warning: " << w << "\n";
          if (tags.empty()) io::write_hex_mesh(a->out, m, {}, opt);
          else io::write_hex_mesh(a->out, m, {}, opt, tags);
          std::cerr << a->out << ": " << m.num_nodes() << " nodes, " << m.num_hexes() << " hexahedra"
                    << (tags.quads.empty() ? "" : ", " + std::to_string(tags.quads.size()) + " tagged boundary quads")
                    << "\n";
        }
      });
    }};
}  // namespace
