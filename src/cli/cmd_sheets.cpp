// funsheet sheets MESH [--json]: the primal sheets (Def. 3) and chords (Def. 4) of a hex
// mesh with the same ids as `check` and its VTK output: per sheet its hexes, whether it
// self-intersects or self-touches, whether it is closed, the surfaces it touches and its
// fun-sheet levels; per chord its hexes and its two sheets.
#include <iostream>

#include "cli/analysis.hpp"
#include "cli/command.hpp"

namespace {
struct SheetsArgs {
  funsheet::cli::AnalysisOptions analysis;
  bool json = false;
};

funsheet::cli::Command reg{
    "sheets", "List the primal sheets and chords of a hex mesh", [](CLI::App& app) {
      auto a = std::make_shared<SheetsArgs>();
      funsheet::cli::add_analysis_options(app, a->analysis);
      app.add_flag("--json", a->json, "print one JSON object {sheets: [...], chords: [...]}");
      app.callback([a] {
        using namespace funsheet;
        auto r = cli::analyse(a->analysis);
        for (const auto& w : r->warnings) std::cerr << "funsheet: warning: " << w << "\n";
        auto j = cli::sheets_json(*r);
        if (a->json) {
          std::cout << j.dump(2) << "\n";
          return;
        }
        std::cout << r->options.mesh_path << ": " << j["sheets"].size() << " sheets, "
                  << j["chords"].size() << " chords\n";
        for (const auto& s : j["sheets"]) {
          std::cout << "sheet " << s["id"] << ": " << s["hexes"] << " hexes";
          if (s["self_intersecting"].get<bool>()) std::cout << ", self-intersecting";
          if (s["self_touching"].get<bool>()) std::cout << ", self-touching";
          if (s["closed"].get<bool>()) std::cout << ", closed";
          std::cout << ", surfaces touched " << s["surfaces_touched"].dump();
          if (!s["levels"].empty()) std::cout << ", fun levels " << s["levels"].dump();
          std::cout << "\n";
        }
        for (const auto& k : j["chords"])
          std::cout << "chord " << k["id"] << ": " << k["hexes"] << " hexes, sheets "
                    << k["sheets"].dump() << "\n";
      });
    }};
}  // namespace
