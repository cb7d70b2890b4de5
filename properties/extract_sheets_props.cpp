// Properties of extract_sheets (ops/extract_sheets.hpp, issue 10): extracting a set of
// sheets at once is the order-free result of every successful sequence of single
// extractions of the same sheets, and undoes a pillow. Default counts are CI-sized;
// scripts/fuzz-ops runs them at more cases. Cases are tagged and the shares the properties
// name are checked (coverage.hpp).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "dual/sheets.hpp"
#include "coverage.hpp"
#include "failure_dump.hpp"
#include "extract_sequence.hpp"
#include "generators.hpp"
#include "mesh/reference_hex.hpp"
#include "mesh/validity.hpp"
#include "ops/extract.hpp"
#include "ops/extract_sheets.hpp"
#include "ops/pillow.hpp"

using namespace funsheet;
using funsheet::test::FailureDump;
using funsheet::test::extract_in_sequence;
using funsheet::test::name_by_input;
using funsheet::test::Named;
using funsheet::test::Sequence;

namespace {

/// A random mesh with sheets that can go: half of the cases pillow a random surface first.
gen::LabelledMesh mesh_with_sheets() {
  gen::LabelledMesh M = *gen::any_mesh();
  RC_TAG(gen::mesh_kind(M));
  if (gen::coin()) {
    gen::Surface F = *gen::pillow_surface(M.mesh);
    RC_ASSERT(pillow(M.mesh, M.labels, F.F).ok());
    M.what += " pillowed (" + F.kind + ")";
    RC_TAG("pillowed first");
  }
  return M;
}

}  // namespace

// A set is accepted or refused for its quotient (extract_sheets judges self-intersecting and
// self-touching sheets by the quotient too: self_crossing and doublets meshes put one in 3/4
// of their sets, 30 % of the cases expected).
FUNSHEET_PROP(ExtractSetProperties, EverySuccessfulSequenceGivesTheSet,
              {.min_shares = test::Shares{{{"set: none"}, 0.10},
                              {{"set: incompatible_entities"}, 0.10},
                              {{"set: holds a self-intersecting sheet"}, 0.03},
                              {{"set: holds a self-touching sheet"}, 0.03},
                              {{"a sequence succeeds"}, 0.05},
                              {{"2-4 sheets"}, 0.40}} +
                             gen::every_mesh(0.04)}) {
  const gen::LabelledMesh M = mesh_with_sheets();
  const Topology t = build_topology(M.mesh);
  const Sheets S = primal_sheets(M.mesh, t);
  // A random set of 1..4 sheets; when the mesh has self-intersecting or self-touching sheets
  // (Sheets' flags), 3/4 of the sets hold one of them.
  std::vector<Index> all(S.count());
  std::iota(all.begin(), all.end(), 0);
  std::mt19937 rng(gen::seed());
  std::shuffle(all.begin(), all.end(), rng);
  const bool special = gen::uniform(0, 4) > 0;
  for (size_t i = 0; special && i < all.size(); ++i)
    if (S.self_intersecting[all[i]] || S.self_touching[all[i]]) {
      std::swap(all[0], all[i]);
      break;
    }
  const size_t k = gen::uniform<size_t>(1, std::min<size_t>(4, all.size()) + 1);
  const std::vector<Index> set(all.begin(), all.begin() + k);
  bool crossing = false, touching = false;
  for (Index i : set) (S.self_intersecting[i] ? crossing : touching) |= S.self_intersecting[i] || S.self_touching[i];
  if (crossing) RC_TAG("set: holds a self-intersecting sheet");
  if (touching) RC_TAG("set: holds a self-touching sheet");
  FailureDump dump("extract_set", M.mesh, M.labels, {}, M.what);
  HexMesh m = M.mesh;
  FaceLabels L = M.labels;
  ExtractSetResult r = extract_sheets(m, L, t, S, set);
  RC_TAG(std::string("set: ") + to_string(r.refusal));
  if (!r.ok()) {  // refused: untouched
    RC_ASSERT(m.hexes == M.mesh.hexes);
    RC_ASSERT(m.nodes == M.mesh.nodes);
    RC_ASSERT(L == M.labels);
    RC_ASSERT(!r.defects.empty());
  } else {  // valid, sheets minus the set, every other sheet with its surviving hexes
    const Topology t2 = build_topology(m);
    for (const Diagnostic& d : validate(m, t2, 1)) RC_ASSERT(!is_combinatorial(d.problem));
    RC_ASSERT(primal_sheets(m, t2).count() == S.count() - static_cast<Index>(k));
  }
  // Two random orders of single extractions; every one that succeeds gives the same hexes
  // (up to node renaming: nodes named by input nodes) and labels.
  const Named set_named = r.ok() ? name_by_input(M.mesh, m, L, r.quotient.node_map, r.quotient.hex_map) : Named{};
  int succeeded = 0;
  for (int trial = 0; trial < 2; ++trial) {
    std::vector<size_t> order(k);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    Sequence q = extract_in_sequence(M.mesh, M.labels, S, set, order);
    if (q.refusal != ExtractRefusal::None) continue;
    ++succeeded;
    if (!r.ok()) RC_FAIL("a sequence succeeds but the set is refused: " + r.message);
    const Named seq_named = name_by_input(M.mesh, q.mesh, q.labels, q.node_map, q.hex_map);
    RC_ASSERT(seq_named.hexes == set_named.hexes);
    RC_ASSERT(seq_named.labels == set_named.labels);
  }
  RC_TAG(succeeded == 0 ? "no sequence succeeds" : "a sequence succeeds");
  RC_TAG(k == 1 ? "1 sheet" : "2-4 sheets");
}

FUNSHEET_PROP(ExtractSetProperties, ExtractingThePillowedSheetGivesBackTheMesh,
              {.min_shares = test::Shares{{{"surface: patch", "surface: hexset-in", "surface: hexset-out"}, 0.30},
                              {{"surface: hexset-in", "surface: hexset-out"}, 0.15}} +
                             gen::every_mesh(0.04)}) {
  gen::LabelledMesh M = *gen::any_mesh();
  gen::Surface F = *gen::pillow_surface(M.mesh);
  RC_TAG(gen::mesh_kind(M), "surface: " + F.kind);
  FailureDump dump("extract_set_pillow", M.mesh, M.labels, F.F, M.what + " / " + F.kind);
  HexMesh m = M.mesh;
  FaceLabels L = M.labels;
  PillowResult p = pillow(m, L, F.F);
  RC_ASSERT(p.ok());
  const Topology t = build_topology(m);
  const Sheets S = primal_sheets(m, t);
  // The new sheets (one per edge-connected component of F): those of the new hexes, along
  // the axis across their quad.
  std::vector<Index> set;
  for (size_t i = 0; i < F.F.size(); ++i)
    set.push_back(S.hex_sheet[p.first_new_hex + static_cast<Index>(i)][ref::face_axis(F.F[i].local)]);
  std::sort(set.begin(), set.end());
  set.erase(std::unique(set.begin(), set.end()), set.end());
  const HexMesh pillowed = m;
  ExtractSetResult r = extract_sheets(m, L, t, S, set);
  // F through a doublet's edge: see ExtractProperties.ExtractingThePillowedSheetsGivesBackTheMesh.
  if (gen::low_valence_edge_on(build_topology(M.mesh), F.F) && r.refusal == ExtractRefusal::LowValenceEdge) {
    RC_TAG("refused: would restore a doublet");
    RC_ASSERT(m.hexes == pillowed.hexes);
    return;
  }
  RC_ASSERT(r.message == "");
  // Isomorphic to the original: its nodes come back (each class = a node and its twin, the
  // original, with the smaller id, names it), its hexes in their order, its labels.
  RC_ASSERT(m.num_nodes() == M.mesh.num_nodes());
  RC_ASSERT(m.num_hexes() == M.mesh.num_hexes());
  const Named named = name_by_input(pillowed, m, L, r.quotient.node_map, r.quotient.hex_map);
  for (Index h = 0; h < M.mesh.num_hexes(); ++h) RC_ASSERT(named.hexes[h] == M.mesh.hexes[h]);
  for (Index h = M.mesh.num_hexes(); h < pillowed.num_hexes(); ++h) RC_ASSERT(r.quotient.hex_map[h] == kNone);
  RC_ASSERT(L == M.labels);
}
