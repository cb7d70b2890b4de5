// funsheet refine MESH -k K -o OUT [--json]: every hex into K^3 (ops/refine), conforming;
// the face label cell arrays (face_label_0..5), when present, is carried to the output.
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "io/face_labels.hpp"
#include "io/mesh_io.hpp"
#include "ops/quality.hpp"
#include "ops/refine.hpp"

namespace {
struct RefineArgs {
  std::string in, out;
  int k = 2;
  bool json = false;
};

funsheet::cli::Command reg{
    "refine", "Split every hex into K x K x K hexes (conforming, labels carried)",
    [](CLI::App& app) {
      auto a = std::make_shared<RefineArgs>();
      app.add_option("MESH", a->in, "hex mesh (.vtk, .msh, .mesh, .exo)")->required();
      app.add_option("-k", a->k, "subdivisions per hex edge (>= 1)")->required();
      app.add_option("-o,--output", a->out, "output mesh (.vtk, .msh, .mesh, .exo)")->required();
      app.add_flag("--json", a->json, "print a JSON summary");
      app.callback([a] {
        using namespace funsheet;
        io::format_from_path(a->out);  // fail on a bad output name before any work
        if (a->k < 1) throw Error("refine: -k must be >= 1 (got " + std::to_string(a->k) + ")");
        io::Warnings warnings;
        io::Fields fields;
        HexMesh m = io::read_hex_mesh(a->in, &warnings, &fields);
        for (const auto& w : warnings) std::cerr << "funsheet: warning: " << w << "\n";
        FaceLabels labels = io::labels_from_fields(fields, m, a->in);
        const double total = double(m.num_hexes()) * a->k * a->k * a->k;
        if (total > 2e8)
          throw Error(a->in + ": refining " + std::to_string(m.num_hexes()) + " hexes with k = " +
                      std::to_string(a->k) + " would make " + std::to_string(total) +
                      " hexes (limit 2e8)");
        Refined r = refine(m, labels, a->k);
        io::Fields out;
        if (!r.labels.empty()) out.cell = io::face_label_fields(r.labels);
        io::write_hex_mesh(a->out, r.mesh, out);
        QualitySummary q = summarize_quality(r.mesh);
        if (a->json) {
          nlohmann::json j{{"input", a->in},          {"output", a->out},
                           {"k", a->k},               {"nodes_before", m.num_nodes()},
                           {"hexes_before", m.num_hexes()}, {"nodes", r.mesh.num_nodes()},
                           {"hexes", r.mesh.num_hexes()}, {"labels_carried", !r.labels.empty()},
                           {"min_scaled_jacobian", q.min_scaled_jacobian},
                           {"inverted", q.inverted}};
          std::cout << j.dump(2) << "\n";
        } else {
          std::cerr << a->out << ": " << r.mesh.num_nodes() << " nodes, " << r.mesh.num_hexes()
                    << " hexahedra (k = " << a->k << ")\n";
        }
      });
    }};
}  // namespace
