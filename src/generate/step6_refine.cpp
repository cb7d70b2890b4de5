// Step 6 (paper Sect. 3, item 6: "refine each block to the desired density"): the block
// mesh is untangled and smoothed with its nodes kept on their vertex, curve or surface of
// the model (ops/smooth.hpp), each block is split into k^3 hexes, and the refined mesh is
// smoothed again and measured (quality; Hausdorff distance to the model).
#include <algorithm>
#include <limits>
#include <set>

#include "generate/steps.hpp"
#include "mesh/topology.hpp"
#include "model/brep.hpp"
#include "ops/projection.hpp"
#include "ops/refine.hpp"
#include "ops/smooth.hpp"

namespace funsheet::generate::detail {

void refine_step(const BRep& model, const Projector& targets, const GenerateOptions& opt, GenerateResult& R) {
  Stopwatch t0;
  SmoothOptions so;
  so.iterations = opt.smooth_iterations;
  SmoothReport sr = smooth(R.blocks, R.block_labels, targets, so);
  R.smooth_sweeps_blocks = sr.sweeps;
  R.blocks_quality = summarize_quality(R.blocks);
  lap(R, "smooth_blocks", t0);
  say(opt, "step 6: block mesh smoothed on the model: min scaled Jacobian " +
               std::to_string(R.blocks_quality_before_smoothing.min_scaled_jacobian) + " -> " +
               std::to_string(R.blocks_quality.min_scaled_jacobian) + ", " + std::to_string(R.blocks_quality.inverted) +
               " inverted");
  if (opt.keep_stages) R.stages.push_back(hex_stage("05_blocks", R.blocks, R.block_labels));
  t0 = Stopwatch{};
  Refined rf = refine(R.blocks, R.block_labels, opt.refine);
  R.refined = std::move(rf.mesh);
  R.refined_labels = std::move(rf.labels);
  R.refined_block = std::move(rf.parent);  // a refined hex's block is the block it splits
  // The refined mesh is the trilinear split of smoothed blocks: a few sweeps suffice.
  SmoothOptions so2 = so;
  so2.iterations = std::min(so.iterations, opt.smooth_iterations_refined);
  so2.carry_interior = true;  // the sub-hexes follow their block's curved faces
  SmoothReport sr2 = smooth(R.refined, R.refined_labels, targets, so2);
  R.smooth_sweeps_refined = sr2.sweeps;
  R.refined_quality = summarize_quality(R.refined);
  lap(R, "refine_smooth", t0);
  t0 = Stopwatch{};
  R.hausdorff = hausdorff_to_model(R.refined, R.refined_labels, model, targets);
  lap(R, "hausdorff", t0);
  say(opt, "step 6: refined x" + std::to_string(opt.refine) + ": " + std::to_string(R.refined.num_hexes()) +
               " hexes, min scaled Jacobian " + std::to_string(R.refined_quality.min_scaled_jacobian) + ", mean " +
               std::to_string(R.refined_quality.mean_scaled_jacobian) + ", Hausdorff " + std::to_string(R.hausdorff));
  if (opt.keep_stages) R.stages.push_back(hex_stage("06_refined", R.refined, R.refined_labels));
}

/// Two-sided Hausdorff distance between the mesh's boundary and the model's surfaces,
/// sampled: every boundary node and quad centre to the nearest model surface, and samples
/// of every model polygon (corners, edge midpoints, a barycentric grid of its triangles) to
/// the nearest boundary quad.
double hausdorff_to_model(const HexMesh& m, const FaceLabels& labels, const BRep& model, const Projector& targets) {
  Topology t = build_topology(m);
  double d = 0;
  std::vector<int> surfaces;
  for (size_t s = 0; s < model.surfaces.size(); ++s)
    if (targets.has_surface(static_cast<int>(s))) surfaces.push_back(static_cast<int>(s));
  auto to_model = [&](const Vec3& p) {
    double best = std::numeric_limits<double>::infinity();
    for (int s : surfaces) best = std::min(best, norm(targets.project_to_surface(s, p) - p));
    return best;
  };
  std::vector<char> seen(m.nodes.size(), 0);
  std::set<int> mesh_labels;
  for (Index f : t.boundary_faces) {
    const HexFace& hf = t.face_hexes[f][0];
    mesh_labels.insert(labels[hf.hex][hf.local]);
    Vec3 c{0, 0, 0};
    for (Index v : t.faces[f]) {
      c += m.nodes[v] / 4.0;
      if (!seen[v]) {
        seen[v] = 1;
        d = std::max(d, to_model(m.nodes[v]));
      }
    }
    d = std::max(d, to_model(c));
  }
  Projector mesh_targets = Projector::from_mesh(m, t, labels);
  auto to_mesh = [&](const Vec3& p) {
    double best = std::numeric_limits<double>::infinity();
    for (int l : mesh_labels)
      if (mesh_targets.has_surface(l)) best = std::min(best, norm(mesh_targets.project_to_surface(l, p) - p));
    return best;
  };
  for (size_t pi = 0; pi < model.polygons.size(); ++pi) {
    std::vector<Vec3> poly;
    for (Index v : model.polygons[pi]) poly.push_back(model.points[v]);
    Vec3 n{0, 0, 0};
    for (size_t i = 0; i < poly.size(); ++i) n += cross(poly[i], poly[(i + 1) % poly.size()]);
    for (const auto& tri : triangulate_polygon(poly, n)) {
      const Vec3 &a = poly[tri[0]], &b = poly[tri[1]], &c = poly[tri[2]];
      const int N = 4;
      for (int i = 0; i <= N; ++i)
        for (int j = 0; i + j <= N; ++j) {
          double u = double(i) / N, v = double(j) / N;
          d = std::max(d, to_mesh(a + (b - a) * u + (c - a) * v));
        }
    }
  }
  return d;
}


}  // namespace funsheet::generate::detail
