// Properties of the operations (issue 3): THex, pillow, sheet extraction, on random meshes
// and random pillow surfaces from generators.hpp. Default counts are CI-sized; scripts/fuzz-ops
// runs them at more cases (RC_PARAMS), and a failure leaves the shrunk counterexample in
// funsheet-failures/<property>.vtk (see failure_dump.hpp). Every property tags its cases
// (mesh generator, surface kind, sheet kind, refusal code) and states the shares its name
// needs (coverage.hpp): a run that misses them fails.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "dual/sheets.hpp"
#include "coverage.hpp"
#include "failure_dump.hpp"
#include "fundamental/association.hpp"
#include "fundamental/fundamental.hpp"
#include "generators.hpp"
#include "geom_generators.hpp"
#include "mesh/validity.hpp"
#include "ops/extract.hpp"
#include "ops/pillow.hpp"

using namespace funsheet;
using funsheet::test::FailureDump;
using funsheet::test::MinShare;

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

FUNSHEET_PROP(ThexProperties, FourHexesPerTetOneSimpleSheetPerVertexAllPositive,
              {.min_shares = {{{"interior points: 1-9"}, 0.20}, {{"interior points: 10-19"}, 0.20}}}) {
  // (random_tets: a box's 8 corners and 0..19 random interior points, uniformly.)
  TetMesh tets = *gen::random_tets();
  const size_t k = tets.nodes.size() - 8;
  RC_TAG(k == 0 ? "interior points: 0" : k < 10 ? "interior points: 1-9" : "interior points: 10-19");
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

namespace {
/// pillow_surface()'s kinds: patches and hex-set boundaries (75 % expected) >= 30 %,
/// hex sets (37.5 % expected, less where the fix-up swallows every hex) >= 15 %.
const std::vector<MinShare> kPillowKinds{
    {{"surface: patch", "surface: hexset-in", "surface: hexset-out"}, 0.30},
    {{"surface: hexset-in", "surface: hexset-out"}, 0.15},
    {{"surface: boundary"}, 0.08}};
}  // namespace

FUNSHEET_PROP(PillowProperties, ValidHexesPlusFSheetsPlusComponentsNewSheetSimple,
              {.min_shares = kPillowKinds + gen::every_mesh(0.04)}) {
  gen::LabelledMesh M = *gen::any_mesh();
  gen::Surface S = *gen::pillow_surface(M.mesh);
  FailureDump dump("pillow", M.mesh, M.labels, S.F, M.what + " / " + S.kind);
  RC_TAG(gen::mesh_kind(M), "surface: " + S.kind);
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

FUNSHEET_PROP(PillowProperties, PillowOfABoundarySurfaceCapturesIt,
              {.min_shares = test::Shares{{{"surface: boundary"}, 0.12},
                              {{"surface: one labelled surface"}, 0.12},
                              {{"surface: patch"}, 0.12}} +
                             gen::every_mesh(0.04)}) {
  // Pillow the whole boundary, one labelled surface, or a boundary patch (a third each).
  // Def 9 is checked directly (with Hs the hexes having a face on the pillowed quads, i.e.
  // after the pillow the boundary quads on F's original nodes: one sheet P holds every hex of
  // Hs exactly once, through the edge group transversal to its face), and with the checker's
  // captures() on the association carried by the labels, for every pillowed surface: each
  // surface of the whole boundary, the labelled surface, or the patch made a surface of its
  // own (its quads relabelled with a fresh surface id before the pillow).
  gen::LabelledMesh M = *gen::any_mesh();
  Topology t0 = build_topology(M.mesh);
  std::mt19937 rng(gen::seed());
  const int mode = gen::uniform(0, 3);
  std::vector<int> surfaces;
  gen::Surface S;
  const std::set<int> all = boundary_surface_labels(M.mesh, t0, M.labels);
  if (mode == 0) {
    S = gen::whole_boundary(M.mesh, t0);
    surfaces.assign(all.begin(), all.end());
  } else if (mode == 1) {
    const int l = *std::next(all.begin(), gen::uniform<size_t>(0, all.size()));
    surfaces = {l};
    S.F = surface_quads(M.mesh, t0, M.labels, surfaces);
    S.kind = "one labelled surface";
    S.on_boundary = true;
  } else {
    S = gen::boundary_patch(M.mesh, t0, gen::uniform(1, static_cast<int>(t0.boundary_faces.size()) + 1), rng);
    const int fresh = *all.rbegin() + 1;
    for (const HexFace& q : S.F) M.labels[q.hex][q.local] = fresh;
    surfaces = {fresh};
  }
  RC_TAG(gen::mesh_kind(M), "surface: " + S.kind);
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
  // Def 9 by the checker (fundamental/fundamental.hpp) for every pillowed surface.
  Chords c = primal_chords(m, t, s);
  Association assoc = association_from_labels(m, t, L);
  MeshOnModel g(m, t, s, c, assoc);
  for (int l : surfaces) {
    Capture cap = captures(g, P, l);
    RC_ASSERT(cap.reason() == "");
    RC_ASSERT(cap.captures);
  }
}

FUNSHEET_PROP(PillowProperties, ACrossingQuadSetPillowsAsTwoPartsInTurn,
              {.min_shares = {{{"sides: ++"}, 0.12}, {{"sides: +-"}, 0.12}, {{"sides: -+"}, 0.12}, {{"sides: --"}, 0.12}}}) {
  // Two grid planes x = i and y = j through an nx x ny x nz grid of unit cells (2..5 each),
  // each pillowed from a random side: the set crosses itself along x = i, y = j, so one pillow
  // refuses it (non_manifold_edge); crossing_free_parts gives two parts, each a half of one
  // plane and a half of the other (whatever the sides, one pair of halves faces into the
  // quadrant between them), and the two pillows in turn give a valid, positive mesh with one
  // new hex per quad and two new sheets.
  const int nx = gen::uniform(2, 6), ny = gen::uniform(2, 6), nz = gen::uniform(2, 6);
  const int i = gen::uniform(1, nx), j = gen::uniform(1, ny);
  const int sx = gen::uniform(0, 2) ? 1 : -1, sy = gen::uniform(0, 2) ? 1 : -1;
  RC_TAG(std::string("sides: ") + (sx > 0 ? "+" : "-") + (sy > 0 ? "+" : "-"));
  HexMesh m = funsheet::box_grid(nx, ny, nz, {double(nx), double(ny), double(nz)});
  FaceLabels L = no_labels(m);
  const std::vector<HexFace> F = funsheet::testing::crossing_planes(m, i, j, sx, sy);  // x = i from sx, y = j from sy
  RC_ASSERT(F.size() == static_cast<size_t>((nx + ny) * nz));
  FailureDump dump("pillow_crossing", m, L, F, std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz));
  {
    HexMesh once = m;
    FaceLabels L1 = L;
    RC_ASSERT(pillow(once, L1, F).refusal == PillowRefusal::NonManifoldEdge);
  }
  const Index sheets0 = primal_sheets(m, build_topology(m)).count();
  const std::vector<std::vector<HexFace>> parts = crossing_free_parts(m, build_topology(m), F);
  RC_ASSERT(parts.size() == 2u);
  // The part facing into the quadrant on sides sx, sy: the half of x = i on side sy of y = j and
  // the half of y = j on side sx of x = i (sizes counted by hand); the other part the rest.
  const size_t half_x = static_cast<size_t>((sy > 0 ? ny - j : j) * nz);
  const size_t half_y = static_cast<size_t>((sx > 0 ? nx - i : i) * nz);
  const std::multiset<size_t> sizes{parts[0].size(), parts[1].size()};
  RC_ASSERT(sizes == (std::multiset<size_t>{half_x + half_y, F.size() - half_x - half_y}));
  for (const std::vector<HexFace>& part : parts) {
    PillowResult r = pillow(m, L, part);
    RC_ASSERT(r.message == "");
    RC_ASSERT(first_combinatorial_problem(m) == "");
    RC_ASSERT(all_positive(m));
  }
  RC_ASSERT(m.num_hexes() == static_cast<Index>(nx * ny * nz + F.size()));
  RC_ASSERT(primal_sheets(m, build_topology(m)).count() == sheets0 + 2);
}

FUNSHEET_PROP(PillowProperties, WholeBoundaryOfAJitteredBoxStaysPositive,
              {.min_shares = {{{"box: jittered interior nodes"}, 0.20}}}) {
  // (Grids with 2 or more cells along every axis have interior nodes, which the generator
  // jitters: 42 % expected.)
  gen::LabelledMesh M = *gen::box_grid();
  Topology t0 = build_topology(M.mesh);
  const bool interior = std::count(t0.is_boundary_node.begin(), t0.is_boundary_node.end(), 0) > 0;
  RC_TAG(interior ? "box: jittered interior nodes" : "box: no interior node");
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

/// The quad set's bookkeeping for a valid pillow set S of x.M.
void describe(Mutable& x) {
  x.faces = face_ids(x.t, x.S.F);
  x.edge_count.clear();
  x.border_nodes.clear();
  for (auto& q : x.S.F)
    for (int le : ref::face_edges(q.local)) ++x.edge_count[x.t.hex_edges[q.hex][le]];
  for (auto [e, c] : x.edge_count)
    if (c == 1) x.border_nodes.insert(x.t.edges[e].begin(), x.t.edges[e].end());
}

/// A mutation's candidates on a valid pillow set: quads to add or indices of x.faces to remove.
using Candidates = std::vector<Index>;

/// A random mesh (any_mesh) and on it the boundary of a random hex set (1..32 hexes, a random
/// side) that check_pillow_set accepts and where `candidates` finds a mutation. Built rather
/// than filtered: up to 24 hex sets (sizes, sides and growth orders from one drawn seed) are
/// tried on a mesh, and up to 8 meshes are drawn, before the case is discarded (small meshes
/// have no hex set with, e.g., a quad away from the border). Tags the mesh, the side and
/// whether the set is closed.
template <class Find>
std::pair<Mutable, Candidates> mutable_surface(Find candidates) {
  for (int mesh = 0; mesh < 8; ++mesh) {
    Mutable x;
    x.M = *gen::any_mesh();
    x.t = build_topology(x.M.mesh);
    std::mt19937 rng(gen::seed());
    const int max_size = std::max(1, std::min<int>(32, x.M.mesh.num_hexes() - 1));
    for (int attempt = 0; attempt < 24; ++attempt) {
      const int size = std::uniform_int_distribution<int>(1, max_size)(rng);
      x.S = gen::hexset_surface(x.M.mesh, x.t, size, rng() & 1, rng);
      if (x.S.F.empty() || !check_pillow_set(x.M.mesh, x.t, x.S.F).ok()) continue;
      describe(x);
      Candidates c = candidates(x);
      if (c.empty()) continue;
      RC_TAG(gen::mesh_kind(x.M), "surface: " + x.S.kind,
             x.border_nodes.empty() ? "surface: closed" : "surface: bordered on the boundary");
      return {std::move(x), std::move(c)};
    }
  }
  RC_DISCARD("no hex set of 8 meshes has a candidate for the mutation");
}

/// One of the candidates, uniformly whatever the case size.
Index pick(const Candidates& c) { return c[gen::uniform<size_t>(0, c.size())]; }

PillowRefusal check_faces(const Mutable& x, const std::vector<Index>& faces) {
  return check_pillow_set(x.M.mesh, x.t, orient_faces(x.M.mesh, x.t, faces, 0)).refusal;
}

/// Every mutation property: 500 cases (about 5 s), each mesh generator in >= 3 % of them (16
/// to 25 % measured; less for meshes that cannot give the mutation, e.g. one hex), discards
/// <= 10 % (the default).
const test::PropertySpec kMutationSpec{.min_shares = gen::every_mesh(0.03), .default_cases = 500};
/// A hole needs a quad of F away from F's border, which lies on the mesh boundary: F must be
/// closed or reach 2 quads deep into the volume, which thin meshes (one-layer sweeps, small
/// polycubes) rarely give; thick THex meshes take 40 % of these cases, voxel grids 5 %.
const test::PropertySpec kHoleSpec{.min_shares = gen::every_mesh(0.015), .default_cases = 500};

}  // namespace

FUNSHEET_PROP(PillowMutations, AHoleIsRefusedAsHole, kHoleSpec) {
  // Remove a quad whose nodes are all inside F (off its border) and whose edges are not on
  // the mesh boundary: its 4 edges become a border loop inside the volume.
  auto [x, cand] = mutable_surface([](const Mutable& x) {
    Candidates c;
    if (x.faces.size() < 2) return c;
    for (size_t i = 0; i < x.faces.size(); ++i) {
      const auto& q = x.t.faces[x.faces[i]];
      bool ok = true;
      for (Index n : q) ok = ok && !x.border_nodes.count(n);
      for (int le : ref::face_edges(x.S.F[i].local))
        ok = ok && !x.t.is_boundary_edge[x.t.hex_edges[x.S.F[i].hex][le]];
      if (ok) c.push_back(static_cast<Index>(i));
    }
    return c;
  });
  auto faces = x.faces;
  faces.erase(faces.begin() + pick(cand));
  FailureDump dump("mutation_hole", x.M.mesh, x.M.labels, orient_faces(x.M.mesh, x.t, faces, 0), x.M.what);
  RC_ASSERT(check_faces(x, faces) == PillowRefusal::Hole);
}

FUNSHEET_PROP(PillowMutations, ADanglingQuadIsRefusedAsNonManifoldEdge, kMutationSpec) {
  // A quad not in F on an edge that already has 2 quads of F.
  auto [x, cand] = mutable_surface([](const Mutable& x) {
    std::set<Index> inF(x.faces.begin(), x.faces.end());
    Candidates c;
    for (auto [e, n] : x.edge_count) {
      if (n != 2) continue;
      for (Index h : x.t.edge_hexes[e]) {
        int le = x.t.local_edge(h, e);
        for (int lf : ref::edge_faces(le)) {
          Index f = x.t.hex_faces[h][lf];
          if (!inF.count(f)) c.push_back(f);
        }
      }
    }
    return c;
  });
  auto faces = x.faces;
  faces.push_back(pick(cand));
  FailureDump dump("mutation_dangling", x.M.mesh, x.M.labels, orient_faces(x.M.mesh, x.t, faces, 0), x.M.what);
  RC_ASSERT(check_faces(x, faces) == PillowRefusal::NonManifoldEdge);
}

FUNSHEET_PROP(PillowMutations, APinchIsRefusedAsPinchedVertex, kMutationSpec) {
  // A quad sharing exactly one node with F.
  auto [x, cand] = mutable_surface([](const Mutable& x) {
    std::set<Index> nodes;
    for (Index f : x.faces) nodes.insert(x.t.faces[f].begin(), x.t.faces[f].end());
    Candidates c;
    for (Index f = 0; f < x.t.num_faces(); ++f) {
      int shared = 0;
      for (Index n : x.t.faces[f]) shared += nodes.count(n);
      if (shared == 1) c.push_back(f);
    }
    return c;
  });
  auto faces = x.faces;
  faces.push_back(pick(cand));
  FailureDump dump("mutation_pinch", x.M.mesh, x.M.labels, orient_faces(x.M.mesh, x.t, faces, 0), x.M.what);
  RC_ASSERT(check_faces(x, faces) == PillowRefusal::PinchedVertex);
}

FUNSHEET_PROP(PillowMutations, AnInteriorFreeBorderIsRefusedAsSuch, kMutationSpec) {
  // Remove a quad with exactly one edge on F's border whose other two nodes are inside F,
  // and with an edge inside the volume: F's border then leaves the boundary.
  auto [x, cand] = mutable_surface([](const Mutable& x) {
    Candidates c;
    if (x.faces.size() < 2) return c;
    for (size_t i = 0; i < x.faces.size(); ++i) {
      const HexFace& q = x.S.F[i];
      int border = 0, inside = 0;
      std::set<Index> border_edge_nodes;
      for (int le : ref::face_edges(q.local)) {
        Index e = x.t.hex_edges[q.hex][le];
        if (x.edge_count.at(e) == 1) {
          ++border;
          border_edge_nodes.insert(x.t.edges[e].begin(), x.t.edges[e].end());
        }
        if (!x.t.is_boundary_edge[e]) ++inside;
      }
      if (border != 1 || inside == 0) continue;
      bool ok = true;
      for (Index n : x.t.faces[x.faces[i]])
        if (!border_edge_nodes.count(n)) ok = ok && !x.border_nodes.count(n);
      if (ok) c.push_back(static_cast<Index>(i));
    }
    return c;
  });
  auto faces = x.faces;
  faces.erase(faces.begin() + pick(cand));
  FailureDump dump("mutation_free_border", x.M.mesh, x.M.labels, orient_faces(x.M.mesh, x.t, faces, 0), x.M.what);
  RC_ASSERT(check_faces(x, faces) == PillowRefusal::InteriorFreeBorder);
}

// ---- Extraction ----

namespace {

/// A random mesh, pillowed first half of the time (sheets that can go). Tags both.
gen::LabelledMesh mesh_maybe_pillowed() {
  gen::LabelledMesh M = *gen::any_mesh();
  RC_TAG(gen::mesh_kind(M));
  if (gen::coin()) {
    gen::Surface S = *gen::pillow_surface(M.mesh);
    RC_ASSERT(pillow(M.mesh, M.labels, S.F).ok());
    M.what += " pillowed (" + S.kind + ")";
    RC_TAG("pillowed first");
  }
  return M;
}

/// A sheet of s: when s has self-intersecting or self-touching sheets (Sheets' flags; the
/// self_crossing and doublets meshes have them), one of those 3/4 of the time, else any.
/// Tags the kind drawn.
Index draw_sheet(const Sheets& s) {
  std::vector<Index> special;
  for (Index i = 0; i < s.count(); ++i)
    if (s.self_intersecting[i] || s.self_touching[i]) special.push_back(i);
  const Index sheet = !special.empty() && gen::uniform(0, 4) > 0 ? special[gen::uniform<size_t>(0, special.size())]
                                                                 : gen::uniform<Index>(0, s.count());
  RC_TAG(s.self_intersecting[sheet] ? "sheet: self-intersecting"
                                    : (s.self_touching[sheet] ? "sheet: self-touching" : "sheet: simple"));
  return sheet;
}

}  // namespace

// Accepted extractions, the two refusals of the sheet itself (Sheets' flags: self_crossing and
// doublets meshes, 15 % each expected) and the commonest of the result, each in a stated share
// of 500 cases (about 4 s); the others: IncrementalSequenceAgreesWithGlobalRebuild.
FUNSHEET_PROP(ExtractProperties, RefusedAndUnchangedOrValidWithOtherSheetsPreserved,
              {.min_shares = test::Shares{{{"refusal: none"}, 0.25},
                              {{"refusal: self_intersecting"}, 0.05},
                              {{"refusal: self_touching"}, 0.05},
                              {{"refusal: incompatible_entities"}, 0.05},
                              {{"sheet: simple"}, 0.30}} +
                             gen::every_mesh(0.10),
               .default_cases = 500}) {
  gen::LabelledMesh M = mesh_maybe_pillowed();
  Topology t0 = build_topology(M.mesh);
  Sheets s0 = primal_sheets(M.mesh, t0);
  const Index sheet = draw_sheet(s0);
  FailureDump dump("extract", M.mesh, M.labels, {}, M.what + " sheet " + std::to_string(sheet));
  HexMesh m = M.mesh;
  FaceLabels L = M.labels;
  ExtractResult r = extract_sheet(m, L, sheet);
  RC_TAG(std::string("refusal: ") + to_string(r.refusal));
  // The sheet's own flags decide its first refusal (ops/extract.hpp).
  if (s0.self_intersecting[sheet]) RC_ASSERT(r.refusal == ExtractRefusal::SelfIntersecting);
  else if (s0.self_touching[sheet]) RC_ASSERT(r.refusal == ExtractRefusal::SelfTouching);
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

FUNSHEET_PROP(ExtractProperties, ExtractingThePillowedSheetsGivesBackTheMesh,
              {.min_shares = kPillowKinds + gen::every_mesh(0.04)}) {
  gen::LabelledMesh M = *gen::any_mesh();
  gen::Surface S = *gen::pillow_surface(M.mesh);
  RC_TAG(gen::mesh_kind(M), "surface: " + S.kind);
  FailureDump dump("extract_pillow", M.mesh, M.labels, S.F, M.what + " / " + S.kind);
  // F through a doublet's edge (doublets meshes): the pillow gives that edge new hexes, and
  // taking them away again is refused as low_valence_edge (extraction makes no doublet).
  const bool doublet_on_F = gen::low_valence_edge_on(build_topology(M.mesh), S.F);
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
    if (doublet_on_F && x.refusal == ExtractRefusal::LowValenceEdge) {
      RC_TAG("refused: would restore a doublet");
      return;
    }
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

// The refusal codes the generators are meant to reach, each in a stated share of the cases
// (a case is a sequence of 1..9 extractions; tagged with every code its steps met). 1000 cases
// by default (about 10 s): the rarer codes (glues_boundary, collapses_thin_part,
// invalid_result: 2-4 % of the cases) then show up with a margin. Not reached by these
// generators: degenerate_hex, merges_sheets, removes_other_sheet, surface_lost, empty_result.
FUNSHEET_PROP(ExtractProperties, IncrementalSequenceAgreesWithGlobalRebuild,
              {.min_shares = test::Shares{{{"some refused"}, 0.20},
                                          {{"1-2 accepted", "3+ accepted"}, 0.20},
                                          {{"refusal: none"}, 0.20},
                                          {{"refusal: self_intersecting"}, 0.05},
                                          {{"refusal: self_touching"}, 0.05},
                                          {{"refusal: incompatible_entities"}, 0.20},
                                          {{"refusal: low_valence_edge"}, 0.05},
                                          {{"refusal: duplicate_hex"}, 0.03},
                                          {{"refusal: glues_boundary"}, 0.01},
                                          {{"refusal: collapses_thin_part"}, 0.01},
                                          {{"refusal: invalid_result"}, 0.005}} +
                             gen::every_mesh(0.10),
               .default_cases = 1000}) {
  // A random sequence of extractions, once on a DynamicHexMesh (the incremental path, built
  // once) and once on a HexMesh with the whole result rebuilt and validated after each step
  // (verify_globally). Every step: the same refusal code; when accepted, the compacted
  // dynamic mesh is the global result (nodes, hexes, labels), every live sheet of the
  // dynamic mesh is a sheet of the rebuilt mesh (same hexes), and the boundary face counts
  // per surface match a recount.
  gen::LabelledMesh M = mesh_maybe_pillowed();
  FailureDump dump("extract_sequence", M.mesh, M.labels, {}, M.what);
  const int steps = gen::uniform(1, 10);
  std::mt19937 rng(gen::seed());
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
    RC_TAG(std::string("refusal: ") + to_string(rd.refusal));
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
