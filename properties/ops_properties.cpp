// Properties of the operations (issue 3): THex, pillow, sheet extraction, on random meshes
// and random pillow surfaces from generators.hpp. Default counts are CI-sized; scripts/fuzz-ops
// runs them at >= 10,000 cases (RC_PARAMS), and a failure leaves the shrunk counterexample in
// funsheet-failures/<property>.vtk (see failure_dump.hpp).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "dual/sheets.hpp"
#include "failure_dump.hpp"
#include "fundamental/association.hpp"
#include "fundamental/fundamental.hpp"
#include "generators.hpp"
#include "mesh/validity.hpp"
#include "ops/extract.hpp"
#include "ops/pillow.hpp"

using namespace funsheet;
using funsheet::test::FailureDump;

namespace {

std::string first_combinatorial_problem(const HexMesh& m) {
  Topology t = build_topology(m);
  for (const auto& d : validate(m, t, 1))
    if (is_combinatorial(d.problem)) return d.message;
  return "";
}

bool all_positive(const HexMesh& m) {
  for (Index h = 0; h < m.num_hexes(); ++h)
    for (int c = 0; c < 9; ++c)
      if (!(corner_jacobian(m, h, c) > 0)) return false;
  return true;
}

std::set<int> boundary_surface_labels(const HexMesh& m, const Topology& t, const FaceLabels& L) {
  std::set<int> s;
  for (Index f : t.boundary_faces) {
    HexFace q = t.face_hexes[f][0];
    s.insert(L[q.hex][q.local]);
  }
  return s;
}

/// Labels are consistent: one row per hex; both hexes of an interior face carry the same
/// label, never a surface label; every boundary face carries a surface label.
std::string label_problem(const HexMesh& m, const FaceLabels& L) {
  if (L.size() != m.hexes.size()) return "label rows != hexes";
  Topology t = build_topology(m);
  for (Index f = 0; f < t.num_faces(); ++f) {
    const auto& fh = t.face_hexes[f];
    int a = L[fh[0].hex][fh[0].local];
    if (t.face_valence[f] == 1) {
      if (!(a >= 0 && a < kCutLabelBase)) return "boundary face " + std::to_string(f) + " has label " + std::to_string(a);
    } else {
      int b = L[fh[1].hex][fh[1].local];
      if (a != b) return "interior face " + std::to_string(f) + " has labels " + std::to_string(a) + " and " + std::to_string(b);
      if (a >= 0 && a < kCutLabelBase) return "interior face " + std::to_string(f) + " has surface label " + std::to_string(a);
    }
  }
  return "";
}

std::vector<Index> face_ids(const Topology& t, const std::vector<HexFace>& F) {
  std::vector<Index> out;
  for (auto& q : F) out.push_back(t.hex_faces[q.hex][q.local]);
  return out;
}

/// Sheets as sorted hex sets (a multiset of them).
std::multiset<std::vector<Index>> sheet_sets(const Sheets& s) {
  std::multiset<std::vector<Index>> out;
  for (Index i = 0; i < s.count(); ++i) out.insert({s.sheet_hexes[i].begin(), s.sheet_hexes[i].end()});
  return out;
}

}  // namespace

// ---- THex ----

RC_GTEST_PROP(ThexProperties, FourHexesPerTetOneSimpleSheetPerVertexAllPositive, ()) {
  TetMesh tets = *gen::random_tets();
  ThexResult r = thex(tets);
  FailureDump dump("thex", r.mesh, r.labels, {}, std::to_string(tets.tets.size()) + " tets");
  RC_ASSERT(r.mesh.num_hexes() == 4 * static_cast<Index>(tets.tets.size()));
  RC_ASSERT(first_combinatorial_problem(r.mesh) == "");
  RC_ASSERT(all_positive(r.mesh));
  std::set<Index> used;
  for (auto& T : tets.tets) used.insert(T.begin(), T.end());
  Topology t = build_topology(r.mesh);
  Sheets s = primal_sheets(r.mesh, t);
  RC_ASSERT(s.count() == static_cast<Index>(used.size()));
  for (Index i = 0; i < s.count(); ++i) RC_ASSERT(!s.self_intersecting[i]);
  // No tags: every boundary face has the default label 0, interior faces none.
  RC_ASSERT(label_problem(r.mesh, r.labels) == "");
  RC_ASSERT(boundary_surface_labels(r.mesh, t, r.labels) == std::set<int>{0});
}

// ---- Pillow ----

RC_GTEST_PROP(PillowProperties, ValidHexesPlusFSheetsPlusComponentsNewSheetSimple, ()) {
  gen::LabelledMesh M = *gen::any_mesh();
  gen::Surface S = *gen::pillow_surface(M.mesh);
  FailureDump dump("pillow", M.mesh, M.labels, S.F, M.what + " / " + S.kind);
  RC_TAG(M.what.substr(0, M.what.find(' ')), S.kind);
  Topology t0 = build_topology(M.mesh);
  const Index sheets0 = primal_sheets(M.mesh, t0).count();
  const int components = gen::quad_components(t0, face_ids(t0, S.F));
  const std::set<int> surfaces0 = boundary_surface_labels(M.mesh, t0, M.labels);
  HexMesh m = M.mesh;
  FaceLabels L = M.labels;
  PillowResult r = pillow(m, L, S.F);
  RC_ASSERT(r.message == "");
  RC_ASSERT(r.ok());
  RC_ASSERT(first_combinatorial_problem(m) == "");
  RC_ASSERT(m.num_hexes() == M.mesh.num_hexes() + static_cast<Index>(S.F.size()));
  Topology t = build_topology(m);
  Sheets s = primal_sheets(m, t);
  RC_ASSERT(s.count() == sheets0 + components);
  // The new sheets hold exactly the new hexes, each once, and are simple.
  std::set<Index> new_sheets;
  for (size_t i = 0; i < S.F.size(); ++i)
    new_sheets.insert(s.hex_sheet[r.first_new_hex + i][ref::face_axis(S.F[i].local)]);
  RC_ASSERT(static_cast<int>(new_sheets.size()) == components);
  std::vector<Index> held;
  for (Index p : new_sheets) {
    RC_ASSERT(!s.self_intersecting[p]);
    RC_ASSERT(!s.self_touching[p]);
    held.insert(held.end(), s.sheet_hexes[p].begin(), s.sheet_hexes[p].end());
  }
  std::sort(held.begin(), held.end());
  std::vector<Index> fresh(S.F.size());
  std::iota(fresh.begin(), fresh.end(), r.first_new_hex);
  RC_ASSERT(held == fresh);
  // Association consistent and no surface lost or invented.
  RC_ASSERT(label_problem(m, L) == "");
  RC_ASSERT(boundary_surface_labels(m, t, L) == surfaces0);
}

RC_GTEST_PROP(PillowProperties, PillowOfABoundarySurfaceCapturesIt, ()) {
  // Pillow the whole boundary, one labelled surface, or a boundary patch. Def 9 is checked
  // directly (with Hs the hexes having a face on the pillowed quads, i.e. after the pillow
  // the boundary quads on F's original nodes: one sheet P holds every hex of Hs exactly
  // once, through the edge group transversal to its face), and, for whole surfaces, with
  // the checker's captures() on the association carried by the labels.
  gen::LabelledMesh M = *gen::any_mesh();
  Topology t0 = build_topology(M.mesh);
  std::mt19937 rng(*rc::gen::arbitrary<unsigned>());
  const int mode = *rc::gen::inRange(0, 3);
  std::vector<int> surfaces;
  gen::Surface S;
  if (mode == 0) {
    S = gen::whole_boundary(M.mesh, t0);
    for (int l : boundary_surface_labels(M.mesh, t0, M.labels)) surfaces.push_back(l);
  } else if (mode == 1) {
    std::set<int> all = boundary_surface_labels(M.mesh, t0, M.labels);
    int l = *std::next(all.begin(), *rc::gen::inRange<size_t>(0, all.size()));
    surfaces = {l};
    S.F = surface_quads(M.mesh, t0, M.labels, surfaces);
    S.kind = "surface " + std::to_string(l);
    S.on_boundary = true;
  } else {
    S = gen::boundary_patch(M.mesh, t0, *rc::gen::inRange(1, static_cast<int>(t0.boundary_faces.size()) + 1), rng);
  }
  RC_PRE(gen::quad_components(t0, face_ids(t0, S.F)) == 1);
  FailureDump dump("pillow_capture", M.mesh, M.labels, S.F, M.what + " / " + S.kind);
  std::set<std::array<Index, 4>> quads;
  for (Index f : face_ids(t0, S.F)) {
    auto q = t0.faces[f];
    std::sort(q.begin(), q.end());
    quads.insert(q);
  }
  HexMesh m = M.mesh;
  FaceLabels L = M.labels;
  PillowResult r = pillow(m, L, S.F);
  RC_ASSERT(r.ok());
  Topology t = build_topology(m);
  Sheets s = primal_sheets(m, t);
  std::vector<HexFace> Hs;
  for (Index f : t.boundary_faces) {
    auto q = t.faces[f];
    std::sort(q.begin(), q.end());
    if (quads.count(q)) Hs.push_back(t.face_hexes[f][0]);
  }
  RC_ASSERT(Hs.size() == S.F.size());
  Index P = s.hex_sheet[Hs[0].hex][ref::face_axis(Hs[0].local)];
  for (const HexFace& q : Hs) {
    RC_ASSERT(s.hex_sheet[q.hex][ref::face_axis(q.local)] == P);
    RC_ASSERT(s.multiplicity(q.hex, P) == 1);
    RC_ASSERT(L[q.hex][q.local] >= 0);  // the quads keep their surface labels
  }
  // Def 9 by the checker (fundamental/fundamental.hpp) for every whole pillowed surface.
  Chords c = primal_chords(m, t, s);
  Association assoc = association_from_labels(m, t, L);
  MeshOnModel g(m, t, s, c, assoc);
  for (int l : surfaces) {
    Capture cap = captures(g, P, l);
    RC_ASSERT(cap.reason() == "");
    RC_ASSERT(cap.captures);
  }
}

RC_GTEST_PROP(PillowProperties, WholeBoundaryOfAJitteredBoxStaysPositive, ()) {
  gen::LabelledMesh M = *gen::box_grid();
  Topology t0 = build_topology(M.mesh);
  gen::Surface S = gen::whole_boundary(M.mesh, t0);
  FailureDump dump("pillow_positive", M.mesh, M.labels, S.F, M.what);
  HexMesh m = M.mesh;
  FaceLabels L = M.labels;
  RC_ASSERT(pillow(m, L, S.F).ok());
  RC_ASSERT(all_positive(m));
}

// ---- Mutated pillow surfaces ----

namespace {

struct Mutable {
  gen::LabelledMesh M;
  Topology t;
  gen::Surface S;
  std::vector<Index> faces;  // face ids of S
  std::map<Index, int> edge_count;
  std::set<Index> border_nodes;
};

Mutable valid_interior_surface() {
  Mutable x;
  x.M = *rc::gen::oneOf(gen::box_grid(), gen::voxel_grid(), gen::thex_mesh());
  x.t = build_topology(x.M.mesh);
  std::mt19937 rng(*rc::gen::arbitrary<unsigned>());
  x.S = gen::hexset_surface(x.M.mesh, x.t, *rc::gen::inRange(1, 12), *rc::gen::arbitrary<bool>(), rng);
  RC_PRE(!x.S.F.empty());
  RC_PRE(check_pillow_set(x.M.mesh, x.t, x.S.F).ok());
  x.faces = face_ids(x.t, x.S.F);
  for (auto& q : x.S.F)
    for (int le : ref::face_edges(q.local)) ++x.edge_count[x.t.hex_edges[q.hex][le]];
  for (auto [e, c] : x.edge_count)
    if (c == 1) x.border_nodes.insert(x.t.edges[e].begin(), x.t.edges[e].end());
  return x;
}

PillowRefusal check_faces(const Mutable& x, const std::vector<Index>& faces) {
  return check_pillow_set(x.M.mesh, x.t, orient_faces(x.M.mesh, x.t, faces, 0)).refusal;
}

}  // namespace

RC_GTEST_PROP(PillowMutations, AHoleIsRefusedAsHole, ()) {
  Mutable x = valid_interior_surface();
  // Remove a quad whose nodes are all inside F (off its border) and whose edges are not on
  // the mesh boundary: its 4 edges become a border loop inside the volume.
  std::vector<size_t> cand;
  for (size_t i = 0; i < x.faces.size(); ++i) {
    const auto& q = x.t.faces[x.faces[i]];
    bool ok = true;
    for (Index n : q) ok = ok && !x.border_nodes.count(n);
    for (int le : ref::face_edges(x.S.F[i].local))
      ok = ok && !x.t.is_boundary_edge[x.t.hex_edges[x.S.F[i].hex][le]];
    if (ok) cand.push_back(i);
  }
  RC_PRE(!cand.empty() && x.faces.size() > 1);
  auto faces = x.faces;
  faces.erase(faces.begin() + cand[*rc::gen::inRange<size_t>(0, cand.size())]);
  FailureDump dump("mutation_hole", x.M.mesh, x.M.labels, orient_faces(x.M.mesh, x.t, faces, 0), x.M.what);
  RC_ASSERT(check_faces(x, faces) == PillowRefusal::Hole);
}

RC_GTEST_PROP(PillowMutations, ADanglingQuadIsRefusedAsNonManifoldEdge, ()) {
  Mutable x = valid_interior_surface();
  // A quad not in F on an edge that already has 2 quads of F.
  std::set<Index> inF(x.faces.begin(), x.faces.end());
  std::vector<Index> cand;
  for (auto [e, c] : x.edge_count) {
    if (c != 2) continue;
    for (Index h : x.t.edge_hexes[e]) {
      int le = x.t.local_edge(h, e);
      for (int lf : ref::edge_faces(le)) {
        Index f = x.t.hex_faces[h][lf];
        if (!inF.count(f)) cand.push_back(f);
      }
    }
  }
  RC_PRE(!cand.empty());
  auto faces = x.faces;
  faces.push_back(cand[*rc::gen::inRange<size_t>(0, cand.size())]);
  FailureDump dump("mutation_dangling", x.M.mesh, x.M.labels, orient_faces(x.M.mesh, x.t, faces, 0), x.M.what);
  RC_ASSERT(check_faces(x, faces) == PillowRefusal::NonManifoldEdge);
}

RC_GTEST_PROP(PillowMutations, APinchIsRefusedAsPinchedVertex, ()) {
  Mutable x = valid_interior_surface();
  // A quad sharing exactly one node with F.
  std::set<Index> nodes;
  for (Index f : x.faces) nodes.insert(x.t.faces[f].begin(), x.t.faces[f].end());
  std::vector<Index> cand;
  for (Index f = 0; f < x.t.num_faces(); ++f) {
    int shared = 0;
    for (Index n : x.t.faces[f]) shared += nodes.count(n);
    if (shared == 1) cand.push_back(f);
  }
  RC_PRE(!cand.empty());
  auto faces = x.faces;
  faces.push_back(cand[*rc::gen::inRange<size_t>(0, cand.size())]);
  FailureDump dump("mutation_pinch", x.M.mesh, x.M.labels, orient_faces(x.M.mesh, x.t, faces, 0), x.M.what);
  RC_ASSERT(check_faces(x, faces) == PillowRefusal::PinchedVertex);
}

RC_GTEST_PROP(PillowMutations, AnInteriorFreeBorderIsRefusedAsSuch, ()) {
  Mutable x = valid_interior_surface();
  // Remove a quad with exactly one edge on F's border whose other two nodes are inside F,
  // and with an edge inside the volume: F's border then leaves the boundary.
  std::vector<size_t> cand;
  for (size_t i = 0; i < x.faces.size(); ++i) {
    const HexFace& q = x.S.F[i];
    int border = 0, inside = 0;
    std::set<Index> border_edge_nodes;
    for (int le : ref::face_edges(q.local)) {
      Index e = x.t.hex_edges[q.hex][le];
      if (x.edge_count[e] == 1) {
        ++border;
        border_edge_nodes.insert(x.t.edges[e].begin(), x.t.edges[e].end());
      }
      if (!x.t.is_boundary_edge[e]) ++inside;
    }
    if (border != 1 || inside == 0) continue;
    bool ok = true;
    for (Index n : x.t.faces[x.faces[i]])
      if (!border_edge_nodes.count(n)) ok = ok && !x.border_nodes.count(n);
    if (ok) cand.push_back(i);
  }
  RC_PRE(!cand.empty() && x.faces.size() > 1);
  auto faces = x.faces;
  faces.erase(faces.begin() + cand[*rc::gen::inRange<size_t>(0, cand.size())]);
  FailureDump dump("mutation_free_border", x.M.mesh, x.M.labels, orient_faces(x.M.mesh, x.t, faces, 0), x.M.what);
  RC_ASSERT(check_faces(x, faces) == PillowRefusal::InteriorFreeBorder);
}

// ---- Extraction ----

RC_GTEST_PROP(ExtractProperties, RefusedAndUnchangedOrValidWithOtherSheetsPreserved, ()) {
  gen::LabelledMesh M = *gen::any_mesh();
  // Half of the cases pillow a random surface first, for sheets that can go.
  if (*rc::gen::arbitrary<bool>()) {
    gen::Surface S = *gen::pillow_surface(M.mesh);
    RC_ASSERT(pillow(M.mesh, M.labels, S.F).ok());
  }
  Topology t0 = build_topology(M.mesh);
  Sheets s0 = primal_sheets(M.mesh, t0);
  Index sheet = *rc::gen::inRange<Index>(0, s0.count());
  FailureDump dump("extract", M.mesh, M.labels, {}, M.what + " sheet " + std::to_string(sheet));
  HexMesh m = M.mesh;
  FaceLabels L = M.labels;
  ExtractResult r = extract_sheet(m, L, sheet);
  RC_TAG(to_string(r.refusal));
  // The local validity checks (the default) agree with validating the whole result.
  {
    HexMesh mg = M.mesh;
    FaceLabels Lg = M.labels;
    ExtractOptions global;
    global.verify_globally = true;
    ExtractResult g = extract_sheet(mg, Lg, sheet, global);
    if (g.ok() != r.ok()) RC_FAIL("local: '" + r.message + "' / global: '" + g.message + "'");
    RC_ASSERT(mg.hexes == m.hexes);
    RC_ASSERT(Lg == L);
  }
  if (!r.ok()) {
    RC_ASSERT(!r.message.empty());
    RC_ASSERT(m.hexes == M.mesh.hexes);
    RC_ASSERT(m.nodes == M.mesh.nodes);
    RC_ASSERT(L == M.labels);
    return;
  }
  RC_ASSERT(first_combinatorial_problem(m) == "");
  RC_ASSERT(label_problem(m, L) == "");
  Topology t = build_topology(m);
  Sheets s = primal_sheets(m, t);
  RC_ASSERT(s.count() == s0.count() - 1);
  RC_ASSERT(m.num_hexes() == M.mesh.num_hexes() - static_cast<Index>(s0.sheet_hexes[sheet].size()));
  // Every other sheet keeps its hexes (minus the removed ones).
  std::multiset<std::vector<Index>> expected;
  for (Index i = 0; i < s0.count(); ++i) {
    if (i == sheet) continue;
    std::vector<Index> v;
    for (Index h : s0.sheet_hexes[i])
      if (r.hex_map[h] != kNone) v.push_back(r.hex_map[h]);
    std::sort(v.begin(), v.end());
    expected.insert(v);
  }
  RC_ASSERT(expected == sheet_sets(s));
}

RC_GTEST_PROP(ExtractProperties, ExtractingThePillowedSheetsGivesBackTheMesh, ()) {
  gen::LabelledMesh M = *gen::any_mesh();
  gen::Surface S = *gen::pillow_surface(M.mesh);
  FailureDump dump("extract_pillow", M.mesh, M.labels, S.F, M.what + " / " + S.kind);
  HexMesh m = M.mesh;
  FaceLabels L = M.labels;
  PillowResult p = pillow(m, L, S.F);
  RC_ASSERT(p.ok());
  // The new hexes (and the axis across their quad); extract their sheets one by one.
  std::vector<std::pair<Index, int>> pending;
  for (size_t i = 0; i < S.F.size(); ++i)
    pending.emplace_back(p.first_new_hex + static_cast<Index>(i), ref::face_axis(S.F[i].local));
  // cur[n]: where original node n is now (original ids survive the pillow).
  std::vector<Index> cur(M.mesh.num_nodes());
  std::iota(cur.begin(), cur.end(), 0);
  while (!pending.empty()) {
    Topology t = build_topology(m);
    Sheets s = primal_sheets(m, t);
    ExtractResult x = extract_sheet(m, L, s.hex_sheet[pending[0].first][pending[0].second]);
    RC_ASSERT(x.message == "");
    std::vector<std::pair<Index, int>> next;
    for (auto [h, a] : pending)
      if (x.hex_map[h] != kNone) next.emplace_back(x.hex_map[h], a);
    pending = std::move(next);
    for (Index& c : cur) c = x.node_map[c];
  }
  // Isomorphic to the original: cur is a bijection of the nodes, the hexes are the original
  // hexes (same order) on the mapped nodes, same labels; nodes off F keep their place.
  RC_ASSERT(m.num_nodes() == M.mesh.num_nodes());
  std::vector<Index> sorted = cur;
  std::sort(sorted.begin(), sorted.end());
  for (Index n = 0; n < m.num_nodes(); ++n) RC_ASSERT(sorted[n] == n);
  RC_ASSERT(m.num_hexes() == M.mesh.num_hexes());
  for (Index h = 0; h < m.num_hexes(); ++h)
    for (int k = 0; k < 8; ++k) RC_ASSERT(m.hexes[h][k] == cur[M.mesh.hexes[h][k]]);
  RC_ASSERT(L == M.labels);
  for (Index n = 0; n < M.mesh.num_nodes(); ++n)
    if (p.twin[n] == kNone) RC_ASSERT(m.nodes[cur[n]] == M.mesh.nodes[n]);
}

RC_GTEST_PROP(ExtractProperties, IncrementalSequenceAgreesWithGlobalRebuild, ()) {
  // A random sequence of extractions, once on a DynamicHexMesh (the incremental path, built
  // once) and once on a HexMesh with the whole result rebuilt and validated after each step
  // (verify_globally). Every step: the same refusal code; when accepted, the compacted
  // dynamic mesh is the global result (nodes, hexes, labels), every live sheet of the
  // dynamic mesh is a sheet of the rebuilt mesh (same hexes), and the boundary face counts
  // per surface match a recount.
  gen::LabelledMesh M = *rc::gen::oneOf(gen::thex_mesh(), gen::box_grid(), gen::voxel_grid());
  if (*rc::gen::arbitrary<bool>()) {  // pillow first half of the time: sheets that can go
    gen::Surface S = *gen::pillow_surface(M.mesh);
    RC_ASSERT(pillow(M.mesh, M.labels, S.F).ok());
  }
  FailureDump dump("extract_sequence", M.mesh, M.labels, {}, M.what);
  const int steps = *rc::gen::inRange(1, 10);
  std::mt19937 rng(*rc::gen::arbitrary<unsigned>());
  DynamicHexMesh d = make_dynamic(M.mesh, M.labels);
  HexMesh m = M.mesh;
  FaceLabels L = M.labels;
  std::vector<Index> hex_now(M.mesh.hexes.size());  // dynamic hex id -> hex of m
  std::iota(hex_now.begin(), hex_now.end(), 0);
  int accepted = 0, refused = 0;
  for (int step = 0; step < steps; ++step) {
    std::vector<Index> alive;
    for (Index s = 0; s < d.num_sheet_ids(); ++s)
      if (d.sheet_alive(s)) alive.push_back(s);
    RC_ASSERT(static_cast<Index>(alive.size()) == d.live_sheets);
    if (alive.empty()) break;
    const Index sd = alive[std::uniform_int_distribution<size_t>(0, alive.size() - 1)(rng)];
    const Index h0 = d.sheet_hexes[sd][0];
    const int g0 = d.hex_sheet[h0][0] == sd ? 0 : (d.hex_sheet[h0][1] == sd ? 1 : 2);
    Topology t = build_topology(m);
    Sheets S = primal_sheets(m, t);
    const Index sg = S.hex_sheet[hex_now[h0]][g0];
    ExtractOptions global;
    global.verify_globally = true;
    ExtractResult rg = extract_sheet(m, L, t, S, sg, global);
    ExtractResult rd = extract_sheet(d, sd);
    (rd.ok() ? accepted : refused) += 1;
    if (rg.refusal != rd.refusal)
      RC_FAIL("step " + std::to_string(step) + ": incremental '" + rd.message + "' / global '" +
              rg.message + "'");
    FaceLabels Lc;
    std::vector<Index> hm;
    HexMesh c = compact(d, &Lc, nullptr, &hm);
    RC_ASSERT(c.nodes == m.nodes);
    RC_ASSERT(c.hexes == m.hexes);
    RC_ASSERT(Lc == L);
    if (!rd.ok()) continue;
    hex_now = hm;
    Topology t2 = build_topology(m);
    Sheets S2 = primal_sheets(m, t2);
    std::multiset<std::vector<Index>> dyn;
    for (Index s = 0; s < d.num_sheet_ids(); ++s) {
      if (!d.sheet_alive(s)) continue;
      std::vector<Index> v;
      for (Index h : d.sheet_hexes[s]) v.push_back(hex_now[h]);
      std::sort(v.begin(), v.end());
      dyn.insert(v);
    }
    RC_ASSERT(dyn == sheet_sets(S2));
    std::map<int, Index> count;
    for (Index f : t2.boundary_faces) {
      HexFace q = t2.face_hexes[f][0];
      if (L[q.hex][q.local] >= 0 && L[q.hex][q.local] < kCutLabelBase) ++count[L[q.hex][q.local]];
    }
    for (auto [l, n] : d.surface_faces) RC_ASSERT(n == (count.count(l) ? count[l] : 0));
  }
  RC_TAG(accepted == 0 ? "none accepted" : (accepted < 3 ? "1-2 accepted" : "3+ accepted"),
         refused == 0 ? "none refused" : "some refused");
}
