// funsheet extract MESH --sheet ID -o OUT: sheet extraction (Borden et al. 2002; paper
// Sect. 3 step 5). ID is a primal sheet id (as `funsheet sheets --json` numbers them). When
// the extraction is refused, the reason is printed, nothing is written, and the exit code
// is 1.
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/labelled_mesh.hpp"
#include "dual/sheets.hpp"
#include "mesh/topology.hpp"
#include "ops/extract.hpp"

namespace {
struct ExtractArgs {
  std::string in, out;
  funsheet::Index sheet = -1;
  std::vector<funsheet::Index> protect;
  double feature_angle = 30.0;
  bool json = false, binary = false;
};

funsheet::cli::Command reg{
    "extract", "Extract (collapse) a sheet of a hex mesh", [](CLI::App& app) {
      auto a = std::make_shared<ExtractArgs>();
      app.add_option("MESH", a->in, "hex mesh (.vtk with face_label_0..5, .msh, .mesh)")->required();
      app.add_option("--sheet", a->sheet, "primal sheet id")->required();
      app.add_option("--protect", a->protect, "sheet ids that must not be extracted");
      app.add_option("--feature-angle", a->feature_angle,
                     "degrees, for surfaces when MESH has no face_label_0..5 arrays (default 30)");
      app.add_option("-o,--output", a->out, "output hex mesh")->required();
      app.add_flag("--binary", a->binary, "write binary VTK");
      app.add_flag("--json", a->json, "print a JSON result on stdout");
      app.callback([a] {
        using namespace funsheet;
        io::format_from_path(a->out);
        cli::LabelledMesh m = cli::read_labelled_mesh(a->in, a->feature_angle);
        const Index hexes_before = m.mesh.num_hexes();
        ExtractOptions opt;
        opt.protected_sheets = a->protect;
        // The mesh's topology and sheets (O(mesh), needed to name the sheet), then the
        // extraction itself on them (timed separately: it follows the sheet's size).
        auto t0 = std::chrono::steady_clock::now();
        Topology t = build_topology(m.mesh);
        Sheets s = primal_sheets(m.mesh, t);
        Index sheet_hexes = a->sheet >= 0 && a->sheet < s.count()
                                ? static_cast<Index>(s.sheet_hexes[a->sheet].size())
                                : 0;
        auto t1 = std::chrono::steady_clock::now();
        ExtractResult r = extract_sheet(m.mesh, m.labels, t, s, a->sheet, opt);
        double analysis = std::chrono::duration<double>(t1 - t0).count();
        double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
        if (r.ok()) cli::write_labelled_mesh(a->out, m.mesh, m.labels, {}, a->binary);
        if (a->json) {
          nlohmann::json j{{"input", a->in},
                           {"sheet", a->sheet},
                           {"sheet_hexes", sheet_hexes},
                           {"hexes_before", hexes_before},
                           {"extracted", r.ok()},
                           {"refusal", to_string(r.refusal)},
                           {"message", r.message},
                           {"hexes_after", m.mesh.num_hexes()},
                           {"topology_seconds", analysis},
                           {"extract_seconds", seconds}};
          if (r.ok()) j["output"] = a->out;
          std::cout << j.dump(2) << "\n";
        }
        if (!r.ok()) {
          std::cerr << "funsheet: " << a->in << ": " << r.message << "\n";
          throw cli::Exit{1};
        }
        if (!a->json)
          std::cerr << a->out << ": extracted sheet " << a->sheet << " (" << r.removed_hexes
                    << " hexes removed), " << m.mesh.num_hexes() << " hexahedra\n";
      });
    }};
}  // namespace
