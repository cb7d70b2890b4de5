// Properties of refinement and smoothing (issue 3): refine(k) multiplies a grid's sheets by
// k and its chords by k^2 and carries every label; smoothing a valid jittered grid keeps it
// valid, never lowers the minimum scaled Jacobian and keeps boundary nodes on their
// surfaces (vertices fixed); a grid with displaced interior nodes is untangled. Cases are
// tagged and the shares named are checked (coverage.hpp); sizes are drawn uniformly
// (gen::uniform), whatever rapidcheck's case size.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <random>

#include "dual/sheets.hpp"
#include "coverage.hpp"
#include "failure_dump.hpp"
#include "fundamental/fundamental.hpp"
#include "generators.hpp"
#include "geom_generators.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"
#include "ops/node_entities.hpp"
#include "ops/pillow.hpp"
#include "ops/projection.hpp"
#include "ops/quality.hpp"
#include "ops/refine.hpp"
#include "ops/smooth.hpp"

using namespace funsheet;

namespace {

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5),
// written independently of CGAL to check the projection.
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  Vec3 ab = b - a, ac = c - a, ap = p - a;
  double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  Vec3 bp = p - b;
  double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  Vec3 cp = p - c;
  double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  double den = 1 / (va + vb + vc);
  return a + ab * (vb * den) + ac * (vc * den);
}

// Distance from p to the quads of surface s of mesh m (each quad as triangles 012, 023).
double distance_to_label(const HexMesh& m, const Topology& t, const FaceLabels& l, int s,
                         const Vec3& p) {
  double best = 1e300;
  for (Index f : t.boundary_faces) {
    auto [h, lf] = t.face_hexes[f][0];
    if (l[h][lf] != s) continue;
    const auto& q = t.faces[f];
    for (auto [i, j, k] : {std::array{0, 1, 2}, std::array{0, 2, 3}})
      best = std::min(best, norm(p - closest_on_triangle(p, m.nodes[q[i]], m.nodes[q[j]],
                                                          m.nodes[q[k]])));
  }
  return best;
}

// A box grid of random size, sheared and scaled by a random affine map (sides stay planar
// surfaces; corners stay the only vertices) and jittered within each entity.
HexMesh random_grid(int nx, int ny, int nz, double jitter, double shear, unsigned seed) {
  std::mt19937 rng(seed);
  HexMesh m = funsheet::testing::jittered_grid(nx, ny, nz, {double(nx), double(ny), double(nz)},
                                               jitter, rng);
  for (auto& p : m.nodes) p = Vec3{p.x + shear * p.y, p.y + 0.5 * shear * p.z, p.z};
  return m;
}

}  // namespace

FUNSHEET_PROP(GeomProps, RefineMultipliesSheetsByKAndChordsByKSquared,
              {.min_shares = {{{"k = 1"}, 0.12}, {{"k = 2"}, 0.12}, {{"k = 3"}, 0.12}}}) {
  const int nx = gen::uniform(1, 5), ny = gen::uniform(1, 5), nz = gen::uniform(1, 4), k = gen::uniform(1, 4);
  RC_TAG("k = " + std::to_string(k));
  const double jitter = gen::uniform(0, 20) / 100.0;
  HexMesh m = random_grid(nx, ny, nz, jitter, 0.2, gen::seed());
  FaceLabels l = funsheet::testing::box_side_labels(m);
  Refined r = refine(m, l, k);
  Topology t = build_topology(r.mesh);
  for (const auto& d : validate(r.mesh, t)) RC_ASSERT(!is_combinatorial(d.problem));
  Sheets s = primal_sheets(r.mesh, t);
  Chords c = primal_chords(r.mesh, t, s);
  RC_ASSERT(s.count() == k * (nx + ny + nz));
  RC_ASSERT(c.count() == k * k * (nx * ny + ny * nz + nz * nx));
  RC_ASSERT(r.mesh.num_hexes() == m.num_hexes() * k * k * k);
  // Every boundary face is labelled with a side, each side with k^2 times its faces.
  std::array<int, 6> before{}, after{};
  Topology t0 = build_topology(m);
  for (Index f : t0.boundary_faces) before[l[t0.face_hexes[f][0].hex][t0.face_hexes[f][0].local]]++;
  for (Index f : t.boundary_faces) {
    int lab = r.labels[t.face_hexes[f][0].hex][t.face_hexes[f][0].local];
    RC_ASSERT(lab >= 0 && lab < 6);
    after[lab]++;
  }
  for (int side = 0; side < 6; ++side) RC_ASSERT(after[side] == before[side] * k * k);
}

FUNSHEET_PROP(GeomProps, SmoothingKeepsValidGridsValidAndOnTheirSurfaces,
              {.min_shares = {{{"jitter >= 0.15"}, 0.25}, {{"|shear| >= 0.3"}, 0.25}}}) {
  const int nx = gen::uniform(1, 5), ny = gen::uniform(1, 5), nz = gen::uniform(1, 4);
  const double jitter = gen::uniform(0, 30) / 100.0;
  const double shear = gen::uniform(-60, 61) / 100.0;
  RC_TAG(jitter >= 0.15 ? "jitter >= 0.15" : "jitter < 0.15", std::abs(shear) >= 0.3 ? "|shear| >= 0.3" : "|shear| < 0.3");
  HexMesh m = random_grid(nx, ny, nz, jitter, shear, gen::seed());
  RC_PRE(summarize_quality(m).inverted == 0);
  FaceLabels l = funsheet::testing::box_side_labels(m);
  const HexMesh start = m;
  const Topology t = build_topology(start);
  Projector p = Projector::from_mesh(start, t, l);
  SmoothOptions o;
  o.iterations = 30;
  SmoothReport r = smooth(m, l, p, o);
  RC_ASSERT(r.after.min_scaled_jacobian >= r.before.min_scaled_jacobian);
  RC_ASSERT(r.after.inverted == 0);
  auto ent = node_surface_labels(start, t, l);
  for (Index v = 0; v < m.num_nodes(); ++v) {
    for (int s : ent[v]) RC_ASSERT(distance_to_label(start, t, l, s, m.nodes[v]) < 1e-9);
    if (ent[v].size() >= 3) RC_ASSERT(m.nodes[v] == start.nodes[v]);
  }
}

FUNSHEET_PROP(GeomProps, SmoothingUntanglesDisplacedInteriorNodes,
              {.min_shares = {{{"inverted before"}, 0.20}, {{"n = 3"}, 0.25}, {{"n = 4"}, 0.25}}}) {
  const int n = gen::uniform(3, 5);
  std::mt19937 rng0(1);
  HexMesh m = funsheet::testing::jittered_grid(n, n, n, {1, 1, 1}, 0.0, rng0);
  std::mt19937 rng(gen::seed());
  std::uniform_int_distribution<int> pick(1, n - 1);
  std::uniform_real_distribution<double> u(-1, 1);
  const int moves = gen::uniform(1, n + 3);
  for (int k = 0; k < moves; ++k) {  // displace interior nodes by up to 1.5 cells per axis
    Index v = (pick(rng) * (n + 1) + pick(rng)) * (n + 1) + pick(rng);
    m.nodes[v] += Vec3{u(rng), u(rng), u(rng)} * (1.5 / n);
  }
  RC_TAG("n = " + std::to_string(n), summarize_quality(m).inverted > 0 ? "inverted before" : "valid before");
  FaceLabels l = funsheet::testing::box_side_labels(m);
  Projector p = Projector::from_mesh(m, build_topology(m), l);
  SmoothReport r = smooth(m, l, p);
  RC_ASSERT(r.after.inverted == 0);
}

// ---- With the shared generators (properties/generators.hpp): pillow, fundamentality ----

namespace {

bool fundamental(const HexMesh& m, const FaceLabels& l) {
  Topology t = build_topology(m);
  Sheets s = primal_sheets(m, t);
  Chords c = primal_chords(m, t, s);
  Association a = association_from_labels(m, t, l);
  MeshOnModel g(m, t, s, c, a);
  return is_fundamental(g).fundamental;
}

}  // namespace

// Pillow sets whose border runs along curves, as the generator pillows them (paper step 4):
// the whole boundary, a set of whole box sides, or the interface of a hex set (closed, or
// bordered on the boundary). A boundary patch whose border crosses the inside of a planar
// side is not among them: the pillow layer along that border has hexes with two adjacent
// faces on the one plane, whose corner there has scaled Jacobian 0 whatever the smoother
// does (found by this property; see spec/unit/smooth_test "PatchBorderInsideAPlane").
rc::Gen<gen::Surface> curve_bordered_surface(const HexMesh& m, const FaceLabels& L) {
  return rc::gen::exec([m, L] {
    Topology t = build_topology(m);
    const int kind = gen::uniform(0, 3);
    std::mt19937 rng(gen::seed());
    if (kind == 0) return gen::whole_boundary(m, t);
    if (kind == 1) {
      std::vector<int> sides;
      while (sides.empty())
        for (int s = 0; s < 6; ++s)
          if (std::uniform_int_distribution<int>(0, 1)(rng)) sides.push_back(s);
      gen::Surface S{surface_quads(m, t, L, sides), "sides", true};
      return S;
    }
    int size = gen::uniform(1, std::max(2, m.num_hexes() / 2 + 1));
    gen::Surface S = gen::hexset_surface(m, t, size, gen::coin(), rng);
    return S.F.empty() ? gen::whole_boundary(m, t) : S;
  });
}

FUNSHEET_PROP(GeomProps, PillowThenSmoothKeepsEveryHexPositiveOnGrids,
              {.min_shares = {{{"surface: boundary"}, 0.12}, {{"surface: sides"}, 0.12},
                              {{"surface: hexset-in", "surface: hexset-out"}, 0.10}}}) {
  gen::LabelledMesh M = *gen::box_grid();
  gen::Surface S = *curve_bordered_surface(M.mesh, M.labels);
  test::FailureDump dump("pillow_smooth", M.mesh, M.labels, S.F, M.what + " / " + S.kind);
  RC_TAG("surface: " + S.kind);
  HexMesh m = M.mesh;
  FaceLabels L = M.labels;
  RC_ASSERT(pillow(m, L, S.F).ok());
  const HexMesh pillowed = m;
  const Topology t = build_topology(pillowed);
  Projector p = Projector::from_mesh(pillowed, t, L);
  SmoothReport r = smooth(m, L, p);
  RC_ASSERT(r.after.inverted == 0);
  RC_ASSERT(r.after.min_jacobian > 0);
  // Nodes stayed on the (planar) box sides they lie on, vertices fixed.
  auto ent = node_surface_labels(pillowed, t, L);
  for (Index v = 0; v < m.num_nodes(); ++v) {
    for (int s : ent[v]) RC_ASSERT(distance_to_label(pillowed, t, L, s, m.nodes[v]) < 1e-9);
    if (ent[v].size() >= 3) RC_ASSERT(m.nodes[v] == pillowed.nodes[v]);
  }
}

FUNSHEET_PROP(GeomProps, RefineKeepsFundamentality,
              {.min_shares = {{{"pillowed"}, 0.25}, {{"grid"}, 0.25}, {{"k = 2", "k = 3"}, 0.40}}}) {
  // A box grid is fundamental (6 level 1 sheets), and so is the grid with its whole
  // boundary pillowed (spec/DEFINITIONS.md); refining either by k keeps it fundamental.
  gen::LabelledMesh M = *gen::box_grid();
  const bool pillowed = gen::coin();
  const int k = gen::uniform(1, 4);
  RC_TAG(pillowed ? "pillowed" : "grid", "k = " + std::to_string(k));
  HexMesh m = M.mesh;
  FaceLabels L = M.labels;
  if (pillowed) {
    Topology t = build_topology(m);
    RC_ASSERT(pillow(m, L, boundary_quads(m, t)).ok());
  }
  RC_ASSERT(fundamental(m, L));
  Refined r = refine(m, L, k);
  RC_ASSERT(fundamental(r.mesh, r.labels));
}
