// funsheet thex TETMESH -o OUT: THex (Carey 2002; paper Sect. 3 step 1), each tet into 4
// hexes. Tagged surface triangles of the input become face labels (cell array
// "face_label_0".."face_label_5"); the hex's tet vertex is written as cell array "tet_vertex".
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/labelled_mesh.hpp"
#include "io/mesh_io.hpp"
#include "ops/thex.hpp"

namespace {
struct ThexArgs {
  std::string in, out;
  int default_label = 0;
  bool json = false, binary = false;
};

funsheet::cli::Command reg{
    "thex", "Split every tet of a tet mesh into 4 hexes (THex)", [](CLI::App& app) {
      auto a = std::make_shared<ThexArgs>();
      app.add_option("TETMESH", a->in, "tet mesh (.vtk type 10, .msh, .mesh)")->required();
      app.add_option("-o,--output", a->out, "output hex mesh (.vtk keeps the labels)")->required();
      app.add_option("--default-label", a->default_label,
                     "label of boundary faces on untagged triangles (default 0)");
      app.add_flag("--binary", a->binary, "write binary VTK");
      app.add_flag("--json", a->json, "print a JSON summary on stdout");
      app.callback([a] {
        using namespace funsheet;
        io::format_from_path(a->out);
        io::Warnings warnings;
        TetMesh tets = io::read_tet_mesh(a->in, &warnings);
        for (const auto& w : warnings) std::cerr << "funsheet: warning: " << w << "\n";
        ThexOptions opt;
        opt.default_boundary_label = a->default_label;
        auto t0 = std::chrono::steady_clock::now();
        ThexResult r;
        try {
          r = thex(tets, opt);
        } catch (const Error& e) {
          throw Error(a->in + ": " + e.what());
        }
        double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        io::Fields extra;
        io::Field tv{"tet_vertex", {}, 1, true};
        tv.values.assign(r.hex_vertex.begin(), r.hex_vertex.end());
        extra.cell.push_back(std::move(tv));
        cli::write_labelled_mesh(a->out, r.mesh, r.labels, extra, a->binary);
        if (a->json) {
          nlohmann::json j{{"input", a->in},          {"output", a->out},
                           {"tets", tets.tets.size()}, {"hexes", r.mesh.hexes.size()},
                           {"nodes", r.mesh.nodes.size()}, {"thex_seconds", seconds}};
          std::cout << j.dump(2) << "\n";
        } else {
          std::cerr << a->out << ": " << r.mesh.num_nodes() << " nodes, " << r.mesh.num_hexes()
                    << " hexahedra from " << tets.tets.size() << " tetrahedra\n";
        }
      });
    }};
}  // namespace
