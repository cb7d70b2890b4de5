// funsheet quality MESH [--json]: Verdict's hex Jacobian and scaled Jacobian (ops/quality):
// minimum, mean and maximum scaled Jacobian, minimum Jacobian, the number of hexes with
// scaled Jacobian <= 0, the worst hex and a 20-bin histogram over [-1, 1].
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "io/mesh_io.hpp"
#include "ops/quality.hpp"

namespace {
struct QualityArgs {
  std::string in;
  bool json = false;
};

funsheet::cli::Command reg{
    "quality", "Print the scaled Jacobian quality of a hex mesh (Verdict's definitions)",
    [](CLI::App& app) {
      auto a = std::make_shared<QualityArgs>();
      app.add_option("MESH", a->in, "hex mesh (.vtk, .msh, .mesh, .exo)")->required();
      app.add_flag("--json", a->json, "print a JSON object instead of text");
      app.callback([a] {
        using namespace funsheet;
        io::Warnings warnings;
        HexMesh m = io::read_hex_mesh(a->in, &warnings);
        for (const auto& w : warnings) std::cerr << "funsheet: warning: " << w << "\n";
        QualitySummary q = summarize_quality(m);
        if (a->json) {
          nlohmann::json h = nlohmann::json::array();
          for (int i = 0; i < kHistogramBins; ++i)
            h.push_back({{"lower", QualitySummary::bin_lower(i)},
                         {"upper", QualitySummary::bin_lower(i + 1)},
                         {"count", q.histogram[i]}});
          nlohmann::json j{{"file", a->in},
                           {"hexes", q.hexes},
                           {"min_scaled_jacobian", q.min_scaled_jacobian},
                           {"mean_scaled_jacobian", q.mean_scaled_jacobian},
                           {"max_scaled_jacobian", q.max_scaled_jacobian},
                           {"min_jacobian", q.min_jacobian},
                           {"inverted", q.inverted},
                           {"worst_hex", q.worst_hex},
                           {"histogram", h}};
          std::cout << j.dump(2) << "\n";
          return;
        }
        std::cout << "hexes " << q.hexes << "\nmin_scaled_jacobian " << q.min_scaled_jacobian
                  << "\nmean_scaled_jacobian " << q.mean_scaled_jacobian
                  << "\nmax_scaled_jacobian " << q.max_scaled_jacobian << "\nmin_jacobian "
                  << q.min_jacobian << "\ninverted " << q.inverted << "\nworst_hex "
                  << q.worst_hex << "\nhistogram\n";
        for (int i = 0; i < kHistogramBins; ++i)
          std::cout << "  [" << QualitySummary::bin_lower(i) << ", "
                    << QualitySummary::bin_lower(i + 1) << (i + 1 == kHistogramBins ? "] " : ") ")
                    << q.histogram[i] << "\n";
      });
    }};
}  // namespace
