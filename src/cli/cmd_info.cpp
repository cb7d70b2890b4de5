// funsheet info MESH: reads a hex mesh, builds its topology, primal sheets (Def. 3) and
// chords (Def. 4), and prints the counts. --timings prints the seconds of each phase to
// stderr; --read-only stops after reading (for benchmarks of the readers).
#include <chrono>
#include <iostream>

#include "cli/command.hpp"
#include "dual/sheets.hpp"
#include "io/mesh_io.hpp"
#include "mesh/topology.hpp"

namespace {
struct InfoArgs {
  std::string in;
  bool timings = false, read_only = false;
};

funsheet::cli::Command reg{
    "info", "Read a hex mesh and print its counts (nodes, hexes, edges, faces, sheets, chords)",
    [](CLI::App& app) {
      auto a = std::make_shared<InfoArgs>();
      app.add_option("MESH", a->in, "hex mesh (.vtk, .msh, .mesh, .exo)")->required();
      app.add_flag("--timings", a->timings, "print the seconds of each phase to stderr");
      app.add_flag("--read-only", a->read_only, "only read the file (benchmarks)");
      app.callback([a] {
        using namespace funsheet;
        using Clock = std::chrono::steady_clock;
        auto t0 = Clock::now();
        auto lap = [&](const char* what) {
          auto t1 = Clock::now();
          if (a->timings)
            std::cerr << "time " << what << ": " << std::chrono::duration<double>(t1 - t0).count() << " s\n";
          t0 = t1;
        };
        io::Warnings warnings;
        HexMesh m = io::read_hex_mesh(a->in, &warnings);
        lap("read");
        for (const auto& w : warnings) std::cerr << "funsheet: warning: " << w << "\n";
        std::cout << "nodes " << m.num_nodes() << "\nhexes " << m.num_hexes() << "\n";
        if (a->read_only) return;
        Topology t = build_topology(m);
        lap("topology");
        Sheets s = primal_sheets(m, t);
        lap("sheets");
        Chords c = primal_chords(m, t, s);
        lap("chords");
        Index self = 0;
        for (char x : s.self_intersecting) self += x != 0;
        std::cout << "edges " << t.num_edges() << "\nfaces " << t.num_faces() << "\nboundary_faces "
                  << t.boundary_faces.size() << "\nsheets " << s.count() << "\nchords " << c.count()
                  << "\nself_intersecting_sheets " << self << "\n";
      });
    }};
}  // namespace
