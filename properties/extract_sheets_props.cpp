// Properties of extract_sheets (ops/extract_sheets.hpp, issue 10): extracting a set of
// sheets at once is the order-free result of every successful sequence of single
// extractions of the same sheets, and undoes a pillow. Default counts are CI-sized;
// scripts/fuzz-ops runs them at >= 10,000 cases.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "dual/sheets.hpp"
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
  if (*rc::gen::arbitrary<bool>()) {
    gen::Surface F = *gen::pillow_surface(M.mesh);
    RC_ASSERT(pillow(M.mesh, M.labels, F.F).ok());
    M.what += " pillowed (" + F.kind + ")";
  }
  return M;
}

}  // namespace

RC_GTEST_PROP(ExtractSetProperties, EverySuccessfulSequenceGivesTheSet, ()) {
  const gen::LabelledMesh M = mesh_with_sheets();
  const Topology t = build_topology(M.mesh);
  const Sheets S = primal_sheets(M.mesh, t);
  // A random set of 1..4 sheets.
  std::vector<Index> all(S.count());
  std::iota(all.begin(), all.end(), 0);
  std::mt19937 rng(*rc::gen::arbitrary<unsigned>());
  std::shuffle(all.begin(), all.end(), rng);
  const size_t k = *rc::gen::inRange<size_t>(1, std::min<size_t>(4, all.size()) + 1);
  const std::vector<Index> set(all.begin(), all.begin() + k);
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

RC_GTEST_PROP(ExtractSetProperties, ExtractingThePillowedSheetGivesBackTheMesh, ()) {
  gen::LabelledMesh M = *gen::any_mesh();
  gen::Surface F = *gen::pillow_surface(M.mesh);
  RC_TAG(F.kind);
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
