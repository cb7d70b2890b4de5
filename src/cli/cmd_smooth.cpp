// funsheet smooth MESH -o OUT [--model FILE] [--iterations N] [--method optimize|laplacian]
// [--require-valid] [--json]: untangle and smooth (ops/smooth) with nodes kept on their
// geometric entity. Where the surfaces come from:
//   - the face label cell arrays (face_label_0..5) of MESH when present (labels carried by operations);
//   - else with --model, the association of the boundary with the model (Def. 8, by
//     proximity); else the boundary grouped into surfaces by a feature angle.
// Projection targets: the model's surfaces and curves with --model, else the mesh's own
// initial boundary. The output carries the face labels and a "scaled_jacobian" cell array.
#include <iostream>
#include <optional>
#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "io/face_labels.hpp"
#include "fundamental/association.hpp"
#include "io/mesh_io.hpp"
#include "mesh/topology.hpp"
#include "model/read_model.hpp"
#include "ops/smooth.hpp"

namespace {
struct SmoothArgs {
  std::string in, out, model, method = "optimize";
  int iterations = 100;
  double feature_angle = funsheet::kDefaultFeatureAngle;
  bool json = false, require_valid = false;
};

funsheet::FaceLabels labels_from_association(const funsheet::HexMesh& m,
                                             const funsheet::Topology& t,
                                             const funsheet::Association& as) {
  funsheet::FaceLabels l = funsheet::no_labels(m);
  for (funsheet::Index f : t.boundary_faces) {
    auto [h, lf] = t.face_hexes[f][0];
    l[h][lf] = as.face_surface[f];
  }
  return l;
}

nlohmann::json summary(const funsheet::QualitySummary& q) {
  return {{"min_scaled_jacobian", q.min_scaled_jacobian},
          {"mean_scaled_jacobian", q.mean_scaled_jacobian},
          {"min_jacobian", q.min_jacobian},
          {"inverted", q.inverted}};
}

funsheet::cli::Command reg{
    "smooth", "Untangle and smooth a hex mesh, nodes kept on their surface/curve/vertex",
    [](CLI::App& app) {
      auto a = std::make_shared<SmoothArgs>();
      app.add_option("MESH", a->in, "hex mesh (.vtk, .msh, .mesh, .exo)")->required();
      app.add_option("-o,--output", a->out, "output mesh (.vtk, .msh, .mesh, .exo)")->required();
      app.add_option("--model", a->model, "the model (OFF/OBJ/STL/PLY) to project onto");
      app.add_option("--iterations", a->iterations, "at most this many sweeps (default 100)");
      app.add_option("--method", a->method, "optimize (default) or laplacian");
      app.add_option("--feature-angle", a->feature_angle,
                     "degrees, for surfaces inferred from the boundary (default 30)");
      app.add_flag("--require-valid", a->require_valid,
                   "fail (exit 1, no output) when inverted hexes remain");
      app.add_flag("--json", a->json, "print a JSON summary");
      app.callback([a] {
        using namespace funsheet;
        io::format_from_path(a->out);
        SmoothOptions opt;
        if (a->method == "optimize") opt.method = SmoothMethod::Optimize;
        else if (a->method == "laplacian") opt.method = SmoothMethod::Laplacian;
        else throw Error("smooth: unknown --method '" + a->method + "' (optimize or laplacian)");
        if (a->iterations < 0)
          throw Error("smooth: --iterations must be >= 0 (got " + std::to_string(a->iterations) + ")");
        opt.iterations = a->iterations;
        io::Warnings warnings;
        io::Fields fields;
        HexMesh m = io::read_hex_mesh(a->in, &warnings, &fields);
        for (const auto& w : warnings) std::cerr << "funsheet: warning: " << w << "\n";
        Topology t = build_topology(m);
        FaceLabels labels = io::labels_from_fields(fields, m, a->in);
        std::string source = "face_labels";
        std::optional<BRep> model;
        if (!a->model.empty()) model = read_model(a->model);
        if (labels.empty()) {
          if (model) {
            labels = labels_from_association(m, t, associate_with_model(m, t, *model));
            source = "model";
          } else {
            labels = labels_from_association(m, t, infer_association(m, t, a->feature_angle));
            source = "feature_angle";
          }
        }
        const std::string what = model ? a->model : a->in;
        std::optional<Projector> targets;
        try {
          targets = model ? Projector::from_brep(*model) : Projector::from_mesh(m, t, labels);
        } catch (const Error& e) {
          throw Error(what + ": " + e.what());
        }
        SmoothReport r;
        try {
          r = smooth(m, labels, *targets, opt);
        } catch (const Error& e) {
          throw Error(a->in + ": " + e.what());
        }
        const bool valid = r.after.inverted == 0;
        if (!valid) {
          std::cerr << "funsheet: " << (a->require_valid ? "error" : "warning") << ": " << a->in
                    << ": " << r.after.inverted << " hexes remain inverted after smoothing\n";
        }
        if (valid || !a->require_valid) {
          io::Fields out;
          out.cell = io::face_label_fields(labels);
          io::Field sj{"scaled_jacobian", hex_scaled_jacobians(m), 1, false};
          out.cell.push_back(std::move(sj));
          io::write_hex_mesh(a->out, m, out);
        }
        if (a->json) {
          nlohmann::json j{
              {"input", a->in},
              {"output", valid || !a->require_valid ? nlohmann::json(a->out) : nlohmann::json()},
              {"model", a->model.empty() ? nlohmann::json() : nlohmann::json(a->model)},
              {"labels", source},
              {"method", a->method},
              {"sweeps", r.sweeps},
              {"untangling_sweeps", r.untangling_sweeps},
              {"nodes",
               {{"vertex", r.nodes_by_dimension[0]},
                {"curve", r.nodes_by_dimension[1]},
                {"surface", r.nodes_by_dimension[2]},
                {"volume", r.nodes_by_dimension[3]},
                {"fixed", r.fixed_nodes}}},
              {"before", summary(r.before)},
              {"after", summary(r.after)},
              {"valid", valid}};
          std::cout << j.dump(2) << "\n";
        } else {
          std::cerr << a->in << ": min scaled Jacobian " << r.before.min_scaled_jacobian << " -> "
                    << r.after.min_scaled_jacobian << ", mean " << r.before.mean_scaled_jacobian
                    << " -> " << r.after.mean_scaled_jacobian << ", inverted "
                    << r.before.inverted << " -> " << r.after.inverted << " (" << r.sweeps
                    << " sweeps)\n";
        }
        if (!valid && a->require_valid) throw cli::Exit{1};
      });
    }};
}  // namespace
