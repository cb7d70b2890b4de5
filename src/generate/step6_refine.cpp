// Step 6 (paper Sect. 3, item 6: "refine each block to the desired density"): the block
// mesh is untangled and smoothed with its nodes kept on their vertex, curve or surface of
// the model (ops/smooth.hpp), each block is split into k^3 hexes, and the refined mesh is
// smoothed again and measured (quality; Hausdorff distance to the model), in up to 3 rounds,
// one progress line each. A result with kept secondary sheets is refined at k = 1 only
// (docs/generator.md, "Step 6").
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "dual/sheets.hpp"
#include "generate/steps.hpp"
#include "mesh/bbox.hpp"
#include "mesh/reference_hex.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"
#include "model/brep.hpp"
#include "model/cad.hpp"
#include "ops/bends.hpp"
#include "ops/node_entities.hpp"
#include "ops/projection.hpp"
#include "ops/refine.hpp"
#include "ops/smooth.hpp"

namespace funsheet::generate::detail {

namespace {

// The divisions of each primal sheet of the block mesh (Def. 3) for a refined mesh within
// `tolerance` of the model: a block edge on a curve (or across a surface) whose chord lies a
// sagitta s off it needs about sqrt(s / tolerance) divisions, since the sagitta of a smooth
// arc falls with the square of its divisions; a sheet takes the most any of its edges needs,
// and at least k. tolerance <= 0: k everywhere.
std::vector<int> sheet_divisions(const HexMesh& blocks, const Topology& t, const Sheets& sheets,
                                 const FaceLabels& labels, const Projector& targets, int k, double tolerance,
                                 std::vector<double>& sagitta) {
  std::vector<int> count(sheets.count(), k);
  sagitta.assign(sheets.count(), 0);
  if (labels.empty()) return count;
  std::vector<std::vector<int>> edge_surfaces(t.num_edges());
  for (Index f : t.boundary_faces) {
    const HexFace& hf = t.face_hexes[f][0];
    const int l = labels[hf.hex][hf.local];
    if (l < 0 || is_cut_label(l)) continue;
    for (int e : ref::face_edges(hf.local)) {
      auto& s = edge_surfaces[t.hex_edges[hf.hex][e]];
      if (std::find(s.begin(), s.end(), l) == s.end()) s.push_back(l);
    }
  }
  for (Index e = 0; e < t.num_edges(); ++e) {
    auto s = edge_surfaces[e];
    std::sort(s.begin(), s.end());
    const Vec3 a = blocks.nodes[t.edges[e][0]], b = blocks.nodes[t.edges[e][1]];
    double sag = 0;
    for (double u : {0.25, 0.5, 0.75}) {
      const Vec3 p = a + (b - a) * u;
      if (s.size() == 1 && targets.has_surface(s[0])) sag = std::max(sag, norm(targets.project_to_surface(s[0], p) - p));
      if (s.size() == 2 && targets.has_curve(s[0], s[1])) sag = std::max(sag, norm(targets.project_to_curve(s[0], s[1], p) - p));
    }
    const Index sh = sheets.edge_sheet[e];
    sagitta[sh] = std::max(sagitta[sh], sag);
    if (tolerance > 0 && sag > 0) {
      const double need = std::ceil(std::sqrt(1.2 * sag / tolerance));
      count[sh] = std::max(count[sh], static_cast<int>(std::min(need, double(kMaxDivisions))));
    }
  }
  return count;
}

/// Whether a node's entity (one surface, or the curve between two) is curved: a non-planar
/// surface, or a curve whose points are not on one line.
bool curved_entity(const BRep& model, const std::vector<int>& e) {
  if (e.size() == 1) return e[0] >= 0 && e[0] < static_cast<int>(model.surfaces.size()) && !model.surfaces[e[0]].planar;
  if (e.size() != 2) return false;
  for (const BRep::Curve& c : model.curves) {
    if (!((c.surfaces[0] == e[0] && c.surfaces[1] == e[1]) || (c.surfaces[0] == e[1] && c.surfaces[1] == e[0]))) continue;
    const Vec3 a = model.points[c.points.front()], b = model.points[c.points.back()];
    const double L = norm(b - a);
    if (!(L > 0)) return true;  // closed
    for (Index p : c.points)
      if (norm(cross(b - a, model.points[p] - a)) / L > 1e-9 * L) return true;
  }
  return false;
}

/// The hexes a refinement with `count` divisions per sheet makes.
double hexes_of(const Sheets& sheets, const std::vector<int>& count) {
  double n = 0;
  for (const auto& h : sheets.hex_sheet) n += double(count[h[0]]) * count[h[1]] * count[h[2]];
  return n;
}

/// `wanted` when within `max_hexes`, else the extra divisions over `base` scaled down alike
/// (bisection on the scale) until it fits.
std::vector<int> within_budget(const Sheets& sheets, const std::vector<int>& wanted, const std::vector<int>& base,
                               double max_hexes) {
  if (hexes_of(sheets, wanted) <= max_hexes) return wanted;
  double lo = 0, hi = 1;
  std::vector<int> c = base;
  for (int it = 0; it < 20; ++it) {
    const double a = (lo + hi) / 2;
    std::vector<int> t = base;
    for (size_t s = 0; s < t.size(); ++s) t[s] = base[s] + static_cast<int>(std::floor((wanted[s] - base[s]) * a));
    if (hexes_of(sheets, t) <= max_hexes) lo = a, c = t;
    else hi = a;
  }
  return c;
}

std::string divisions_range(const std::vector<int>& count) {
  if (count.empty()) return "0";
  const auto [lo, hi] = std::minmax_element(count.begin(), count.end());
  return std::to_string(*lo) + ".." + std::to_string(*hi);
}

/// A block mesh with kept secondary sheets is smoothed only up to this many hexes: smoothing
/// costs about 3 ms per hex on a CAD part (a Gmsh sphere's 2,672: 7.4 s, a torus's 24,090:
/// 63 s, each link of the default chain), so 500 hexes stay within about 1.5 s.
constexpr Index kKeptSmoothMaxHexes = 500;

/// A result whose blocks cannot give an ok mesh, refined at k = 1 only (the refined mesh is
/// the block mesh) and without the Hausdorff rounds, for `why`:
///  - kept_sheets: its "blocks" include the kept THex sheets (smoothed when small);
///  - inverted: blocks still inverted after the block smoothing (refining them gives inverted
///    hexes, and takes minutes on a CAD part).
RefinedStage refine_at_k1(const BlockStage& b, const std::string& why) {
  RefinedStage R;
  R.refine_k = 1;
  R.refine_skipped = why + ": refined at k = 1 only (" + std::to_string(b.blocks.num_hexes()) + " hexes), no Hausdorff rounds";
  if (b.blocks_smoothing_skipped)
    R.refine_skipped += "; the block mesh is not smoothed (over " + std::to_string(kKeptSmoothMaxHexes) + " hexes)";
  R.refined = b.blocks;
  R.refined_labels = b.block_labels;
  R.refined_block.resize(b.blocks.hexes.size());
  for (size_t h = 0; h < R.refined_block.size(); ++h) R.refined_block[h] = static_cast<Index>(h);
  R.hausdorff = std::numeric_limits<double>::quiet_NaN();  // not measured
  R.refined_quality = R.placed_quality = b.blocks_quality;
  return R;
}

/// Whether quality a has fewer inverted hexes than b, or as many and a higher minimum.
bool fewer_folds(const QualitySummary& a, const QualitySummary& b) {
  return a.inverted < b.inverted || (a.inverted == b.inverted && a.min_scaled_jacobian > b.min_scaled_jacobian);
}

/// The blocks refined with divisions d and placed on the model (ops/refine.hpp). A block edge
/// that runs beside a curved surface bends with it (a layer's far side along a hole's wall);
/// where a block is thin beside the bend, its refined hexes fold (the off-centre hole: the
/// edge between the layer over the hole and the block above it, bent up, left that block's
/// corner at 37 degrees, and 3 hexes inverted). So the block edges that bent, of every block
/// with an inverted refined hex, are kept straight, and the blocks placed again, up to 4
/// times, as long as that lowers the count of inverted hexes. Returns the first placement,
/// then the one with the fewest inverted hexes (then the highest minimum scaled Jacobian)
/// when that is another, and when that still folds, the blocks placed with every edge graded;
/// each with its quality. The edges of the blocks that fold are graded too
/// (place_on_model): at the full turning share a projection that kinks stacks nodes (the bosses
/// on a half cylinder fold 106 and 72 hexes so), while the full share resolves small fillets
/// elsewhere (graded everywhere, pythonocc's sample part ends 0.69 from its model after the
/// first round, against 0.25; its tolerance 0.40).
struct Placement {
  Refined refined;
  QualitySummary quality;
  bool all_graded = false;  // every edge graded: a fallback, not kept for being valid
};
std::vector<Placement> placements(const BlockStage& b, const Divisions& d, const Projector& targets) {
  std::set<std::array<Index, 2>> straight, graded;
  std::vector<Placement> out;
  QualitySummary best_q;
  for (int attempt = 0; attempt < 4; ++attempt) {
    Refined rf = refine(b.blocks, b.block_labels, d);
    const std::vector<std::array<Index, 2>> bent = place_on_model(rf, b.blocks, d, targets, straight, graded);
    const QualitySummary q = summarize_quality(rf.mesh);
    const bool better = attempt == 0 || fewer_folds(q, best_q);
    if (!better) break;
    if (out.size() == 2) out.pop_back();
    out.push_back({std::move(rf), q});
    best_q = q;
    if (q.inverted == 0) break;
    // The edges of the blocks with an inverted hex: graded, and straight where they bent.
    const Refined& last = out.back().refined;
    std::set<Index> folded;
    for (Index h = 0; h < last.mesh.num_hexes(); ++h)
      if (scaled_jacobian(last.mesh, h) <= 0) folded.insert(last.parent[h]);
    const size_t before = straight.size() + graded.size();
    for (Index k : folded)
      for (int e = 0; e < 12; ++e) {
        std::array<Index, 2> c{b.blocks.hexes[k][ref::kEdges[e][0]], b.blocks.hexes[k][ref::kEdges[e][1]]};
        if (c[0] > c[1]) std::swap(c[0], c[1]);
        graded.insert(c);
        if (std::binary_search(bent.begin(), bent.end(), c)) straight.insert(c);
      }
    if (straight.size() + graded.size() == before) break;  // nothing left to change
  }
  if (out.back().quality.inverted > 0) {  // and every edge graded, from the start
    for (const Hex& k : b.blocks.hexes)
      for (const auto& e : ref::kEdges) graded.insert({std::min(k[e[0]], k[e[1]]), std::max(k[e[0]], k[e[1]])});
    Refined rf = refine(b.blocks, b.block_labels, d);
    place_on_model(rf, b.blocks, d, targets, {}, graded);
    const QualitySummary q = summarize_quality(rf.mesh);
    out.push_back({std::move(rf), q, true});
  }
  return out;
}

/// One refinement of the blocks with `count` divisions per sheet: nodes placed on the model,
/// smoothed (on a CAD part the nodes on curved entities kept where placed), Hausdorff measured.
void refine_once(const BRep& model, const Projector& targets, const GenerateOptions& opt, const BlockStage& b,
                 const Sheets& sheets, const std::vector<int>& count, RefinedStage& R, Stages stages) {
  const Divisions d = divisions_from_sheets(sheets, count);
  std::vector<Placement> placed = placements(b, d, targets);
  // The nodes are on the model already (place_on_model): a few sweeps even them out.
  SmoothOptions so;
  so.iterations = std::min(opt.smooth_iterations, opt.smooth_iterations_refined);
  // On a CAD part, nodes on curved surfaces and curves stay where place_on_model put them
  // on the exact geometry: sliding there trades the model's shape for quality (a hole's wall
  // left with 100-degree chords); the nodes on planes and straight curves, and inside,
  // untangle and smooth. On a faceted model they were placed on the facets, and smoothing
  // them along the facets is what evens them out (gmds' quarter crown: min SJ 0.04 kept).
  if (model.cad) so.keep = [&](const std::vector<int>& e) { return curved_entity(model, e); };
  // A placement valid by construction is kept. When the best one still folds, every
  // placement tried is smoothed and the best smoothed mesh kept: within the Hausdorff
  // tolerance first, then by its inverted hexes, then its minimum. Straightening part of the
  // bent edges can leave the rest to fold worse (a blind hole 1.18 across, 0.90 deep: 0.48
  // from the first, 0.32 so); a blind hole 0.88 across, 1.92 deep, ends 0.21 from those and
  // 0.86 with every edge graded; pythonocc's sample part, graded everywhere, is valid as placed
  // but 0.69 from its model (tolerance 0.40), 0.25 from the others.
  size_t chosen = placed.size() - 1;
  std::vector<HexMesh> smoothed;
  std::vector<int> sweeps;
  std::vector<double> hausdorff;
  if ((placed.back().all_graded || placed.back().quality.inverted > 0) && placed.size() > 1) {
    std::vector<QualitySummary> q;
    auto better = [&](size_t i, size_t c) {  // R.hausdorff_bound <= 0: no tolerance
      const bool in_i = hausdorff[i] <= R.hausdorff_bound, in_c = hausdorff[c] <= R.hausdorff_bound;
      return in_i != in_c ? in_i : fewer_folds(q[i], q[c]);
    };
    chosen = 0;
    for (const Placement& p : placed) {
      smoothed.push_back(p.refined.mesh);
      sweeps.push_back(smooth(smoothed.back(), p.refined.labels, targets, so).sweeps);
      q.push_back(summarize_quality(smoothed.back()));
      hausdorff.push_back(hausdorff_to_model(smoothed.back(), p.refined.labels, model, targets));
      if (better(q.size() - 1, chosen)) chosen = q.size() - 1;
    }
  }
  Refined& rf = placed[chosen].refined;
  R.placed_quality = placed[chosen].quality;
  R.folded_blocks.clear();
  if (R.placed_quality.inverted > 0)
    for (Index h = 0; h < rf.mesh.num_hexes(); ++h)
      if (scaled_jacobian(rf.mesh, h) <= 0) R.folded_blocks.push_back(rf.parent[h]);
  if (stages) {  // the last round's, as placed: replaces an earlier round's
    std::erase_if(*stages, [](const StageMesh& s) { return s.name == "06_placed"; });
    stages->push_back(hex_stage("06_placed", rf.mesh, rf.labels));
  }
  R.refined_labels = std::move(rf.labels);
  R.refined_block = std::move(rf.parent);  // a refined hex's block is the block it splits
  if (smoothed.empty()) {
    R.refined = std::move(rf.mesh);
    R.smooth_sweeps_refined = smooth(R.refined, R.refined_labels, targets, so).sweeps;
    R.hausdorff = hausdorff_to_model(R.refined, R.refined_labels, model, targets);
  } else {
    R.refined = std::move(smoothed[chosen]);
    R.smooth_sweeps_refined = sweeps[chosen];
    R.hausdorff = hausdorff[chosen];
  }
  for (Index h = 0; h < R.refined.num_hexes(); ++h)
    if (scaled_jacobian(R.refined, h) <= 0) R.folded_blocks.push_back(R.refined_block[h]);
  std::sort(R.folded_blocks.begin(), R.folded_blocks.end());
  R.folded_blocks.erase(std::unique(R.folded_blocks.begin(), R.folded_blocks.end()), R.folded_blocks.end());
}

/// The progress line of one refinement round: divisions, hexes, Hausdorff vs tolerance.
std::string round_line(int round, const std::vector<int>& count, const RefinedStage& R, double tolerance) {
  const std::string vs = tolerance <= 0           ? " (no tolerance)"
                         : R.hausdorff <= tolerance ? " <= tolerance " + std::to_string(tolerance)
                                                    : " > tolerance " + std::to_string(tolerance);
  return "step 6: round " + std::to_string(round) + ": " + divisions_range(count) + " divisions per block sheet, " +
         std::to_string(R.refined.num_hexes()) + " hexes, Hausdorff " + std::to_string(R.hausdorff) + vs;
}

/// Each sheet of the block mesh divided alike (so the refinement conforms), as many times as
/// the Hausdorff tolerance asks where the blocks' edges follow curved curves or surfaces;
/// up to 3 rounds, each printed (docs/generator.md, "Step 6").
RefinedStage refine_to_tolerance(const BRep& model, const Projector& targets, const GenerateOptions& opt,
                                 const BlockStage& b, Stages stages) {
  RefinedStage R;
  R.refine_k = opt.refine;
  const Topology bt = build_topology(b.blocks);
  const Sheets sheets = primal_sheets(b.blocks, bt);
  const double tolerance = opt.hausdorff_tolerance * bbox_diagonal(model.points);
  R.hausdorff_bound = tolerance;
  std::vector<double> sagitta;
  std::vector<int> count =
      sheet_divisions(b.blocks, bt, sheets, b.block_labels, targets, opt.refine, tolerance, sagitta);
  count = within_budget(sheets, count, std::vector<int>(count.size(), opt.refine), opt.max_refined_hexes);
  for (int round = 1;; ++round) {
    refine_once(model, targets, opt, b, sheets, count, R, stages);
    R.refine_rounds = round;
    say(opt, round_line(round, count, R, tolerance));
    if (tolerance <= 0 || R.hausdorff <= tolerance || round == 3) break;
    // The estimate fell short: divide the curved sheets further, by the measured ratio.
    const double f = std::sqrt(R.hausdorff / tolerance) * 1.1;
    std::vector<int> wanted = count;
    for (Index s = 0; s < sheets.count(); ++s)
      if (sagitta[s] > 0) wanted[s] = std::min(kMaxDivisions, static_cast<int>(std::ceil(count[s] * f)));
    wanted = within_budget(sheets, wanted, count, opt.max_refined_hexes);
    if (wanted == count) break;  // at kMaxDivisions or at the budget
    count = wanted;
  }
  R.sheet_divisions = count;
  R.refined_quality = summarize_quality(R.refined);
  return R;
}

/// The last progress line of a refinement to the tolerance.
std::string refined_summary(const RefinedStage& R) {
  const bool above = R.hausdorff_bound > 0 && R.hausdorff > R.hausdorff_bound;
  return "refined (" + divisions_range(R.sheet_divisions) + " divisions per block sheet): " +
         std::to_string(R.refined.num_hexes()) + " hexes, min scaled Jacobian " +
         std::to_string(R.refined_quality.min_scaled_jacobian) + ", mean " +
         std::to_string(R.refined_quality.mean_scaled_jacobian) + ", Hausdorff " + std::to_string(R.hausdorff) +
         (above ? " (above the tolerance " + std::to_string(R.hausdorff_bound) +
                      ": after 3 rounds, at " + std::to_string(kMaxDivisions) + " divisions or at the hex budget)"
                : "");
}

/// Keeps the block smoothing from sliding a surface node onto the border of its surface. A
/// block face whose four nodes all come within the association's tolerance of another surface
/// is associated with that one (Def. 8; fundamental/association.hpp: 10^-3 of the model's
/// diagonal), and the blocks are no longer fundamental on the model: a boss near the end of a
/// half cylinder had a face on the curved top squeezed to 0.003 wide along the end's
/// semicircle. A move may not bring a surface node within twice that tolerance of a curve of
/// its surface, unless it was that near already.
class AwayFromCurves {
 public:
  AwayFromCurves(const HexMesh& blocks, const FaceLabels& labels, const BRep& model, const Projector& targets)
      : targets_(targets), near_(2e-3 * bbox_diagonal(model.points)) {
    if (labels.empty()) return;
    entity_ = node_surface_labels(blocks, build_topology(blocks, false), labels);
    for (const BRep::Curve& c : model.curves)
      for (int k = 0; k < 2; ++k)
        if (c.surfaces[k] >= 0 && targets.has_curve(c.surfaces[0], c.surfaces[1]))
          curves_[c.surfaces[k]].push_back(c.surfaces[1 - k]);
  }
  bool allows(Index v, const Vec3& to, const Vec3& from) const {
    if (entity_.empty() || entity_[v].size() != 1) return true;
    const int s = entity_[v][0];
    auto it = curves_.find(s);
    if (it == curves_.end()) return true;
    for (int other : it->second) {
      if (norm(targets_.project_to_curve(s, other, to) - to) < near_ &&
          norm(targets_.project_to_curve(s, other, from) - from) >= near_)
        return false;
    }
    return true;
  }

 private:
  const Projector& targets_;
  double near_;
  std::vector<std::vector<int>> entity_;
  std::map<int, std::vector<int>> curves_;  // per surface, the other surface of each of its curves
};

}  // namespace

/// How far off its surface a block face's centroid may be moved by the block smoothing, over
/// its longer diagonal: below the association's 0.3 (Def. 8 on the blocks), with a margin.
constexpr double kBlockFaceFit = 0.2;

BlockStage smooth_blocks_step(const BRep& model, Extracted x, const Projector& targets, const GenerateOptions& opt,
                              Stages stages) {
  BlockStage b;
  b.blocks = std::move(x.quotient);
  b.block_labels = std::move(x.labels);
  if (x.stage.kept.empty() || b.blocks.num_hexes() <= kKeptSmoothMaxHexes) {
    const BendGuard guard(b.blocks, b.block_labels, model, targets);
    const std::vector<BendMove> bends = guard.move_nodes_into_bends(b.blocks);
    if (!bends.empty())
      say(opt, "step 6: " + std::to_string(bends.size()) + " block nodes moved into the bends of their curves");
    SmoothOptions so;
    so.iterations = opt.smooth_iterations;
    so.face_fit = kBlockFaceFit;
    const AwayFromCurves away(b.blocks, b.block_labels, model, targets);
    so.allow = [&](Index v, const Vec3& from) {  // none leaves its bend, none slides onto a curve
      return guard.allows(b.blocks, v, from) && away.allows(v, b.blocks.nodes[v], from);
    };
    b.smooth_sweeps_blocks = smooth(b.blocks, b.block_labels, targets, so).sweeps;
    b.blocks_quality = summarize_quality(b.blocks);
    say(opt, "step 6: block mesh smoothed on the model: min scaled Jacobian " +
                 std::to_string(x.stage.blocks_quality_before_smoothing.min_scaled_jacobian) + " -> " +
                 std::to_string(b.blocks_quality.min_scaled_jacobian) + ", " + std::to_string(b.blocks_quality.inverted) +
                 " inverted");
  } else {
    b.blocks_smoothing_skipped = true;  // refine_at_k1 says so
    b.blocks_quality = x.stage.blocks_quality_before_smoothing;
  }
  if (stages) stages->push_back(hex_stage("05_blocks", b.blocks, b.block_labels));
  return b;
}

RefinedStage refine_step(const BRep& model, const BlockStage& b, const ExtractStage& e, const Projector& targets,
                         const GenerateOptions& opt, Stages stages) {
  RefinedStage R =
      !e.kept.empty() ? refine_at_k1(b, std::to_string(e.kept.size()) + " secondary sheets kept (status kept_sheets)")
      : b.blocks_quality.inverted > 0
          ? refine_at_k1(b, std::to_string(b.blocks_quality.inverted) + " of " + std::to_string(b.blocks.num_hexes()) +
                                " blocks inverted after smoothing (status inverted)")
          : refine_to_tolerance(model, targets, opt, b, stages);
  R.refined_run = true;
  say(opt, "step 6: " + (R.refine_skipped.empty() ? refined_summary(R) : R.refine_skipped));
  if (stages) stages->push_back(hex_stage("06_refined", R.refined, R.refined_labels));
  return R;
}

/// Two-sided Hausdorff distance between the mesh's boundary and the model's surfaces,
/// sampled: every boundary node and quad centre to the nearest model surface, and samples
/// of every model polygon (corners, edge midpoints, a barycentric grid of its triangles) or,
/// for a CAD part, of its exact faces and edges, to the nearest boundary quad.
double hausdorff_to_model(const HexMesh& m, const FaceLabels& labels, const BRep& model, const Projector& targets) {
  Topology t = build_topology(m);
  double d = 0;
  std::vector<int> surfaces;
  for (size_t s = 0; s < model.surfaces.size(); ++s)
    if (targets.has_surface(static_cast<int>(s))) surfaces.push_back(static_cast<int>(s));
  // A CAD part's projector may hold a planar face by its facets, whose chords cut off the
  // face's round border (a hole's floor: a node on the circle is off the inscribed polygon by
  // its sagitta): a distance that would raise the maximum is taken again on the exact faces.
  auto to_model = [&](const Vec3& p) {
    double best = std::numeric_limits<double>::infinity();
    for (int s : surfaces) best = std::min(best, norm(targets.project_to_surface(s, p) - p));
    if (model.cad && best > d)
      for (int s : surfaces) best = std::min(best, norm(model.cad->closest_on_surface(s, p) - p));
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
  if (model.cad) {
    // A CAD part: samples of its exact, trimmed faces (its facets lie off them by a chord,
    // and beyond a hole's rim a facet's chord is not on the face at all).
    for (int s : surfaces)
      for (const Vec3& p : model.cad->surface_samples(s, 24)) d = std::max(d, to_mesh(p));
    return d;
  }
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
