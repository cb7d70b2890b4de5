// funsheet check MESH [--model FILE] [--feature-angle DEG] [--json] [--vtk OUT.vtk]
//                     [--require-fundamental]
// Checks a hex mesh for the paper's definitions (Defs. 3-14) and says why it is or is not
// fundamental. Exit 0 when the check ran (whatever the verdict), 2 on bad input or usage,
// 1 with --require-fundamental when the mesh is not fundamental.
#include <iostream>

#include "cli/analysis.hpp"
#include "cli/command.hpp"

namespace {
struct CheckArgs {
  funsheet::cli::AnalysisOptions analysis;
  bool json = false, require = false;
  std::string vtk;
};

funsheet::cli::Command reg{
    "check", "Check a hex mesh for the paper's definitions (capture, fun sheets, Def. 14)",
    [](CLI::App& app) {
      auto a = std::make_shared<CheckArgs>();
      a->analysis.keep_intermediates = false;  // check's outputs do not read them
      funsheet::cli::add_analysis_options(app, a->analysis);
      app.add_flag("--json", a->json, "print one JSON object (schema in docs/checking.md)");
      app.add_option("--vtk", a->vtk,
                     "write the mesh with sheet/chord ids, fun-sheet levels, validity, scaled "
                     "Jacobian (cells) and geometric association (points) to this VTK file");
      app.add_flag("--require-fundamental", a->require, "exit 1 when the mesh is not fundamental");
      app.callback([a] {
        using namespace funsheet;
        auto r = cli::analyse(a->analysis);
        for (const auto& w : r->warnings) std::cerr << "funsheet: warning: " << w << "\n";
        if (!a->vtk.empty()) io::write_hex_mesh(a->vtk, r->mesh, cli::check_fields(*r));
        if (a->json)
          std::cout << cli::check_json(*r).dump(2) << "\n";
        else
          std::cout << cli::check_summary(*r);
        if (a->require && !r->report.fundamental) throw cli::Exit{1};
      });
    }};
}  // namespace
