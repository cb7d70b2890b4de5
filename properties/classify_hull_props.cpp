// The derived vertex table on random convex hulls: hulls of random points of a small integer
// grid, whose coplanar triangles merge into polygonal surfaces, so vertices of valence 3 to
// 6 and more occur (valences above kMaxDerivedValence are outside the derived table).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include "coverage.hpp"

#include "classify/classify.hpp"
#include "model/read_model.hpp"

using namespace funsheet;
using namespace funsheet::classify;

namespace {
using Kh = CGAL::Exact_predicates_inexact_constructions_kernel;

// Returns false when the points are degenerate (coplanar).
bool hull_soup(const std::vector<std::array<int, 3>>& pts, std::vector<Vec3>& points,
               std::vector<std::vector<Index>>& tris) {
  std::vector<Kh::Point_3> in;
  for (const auto& p : pts) in.emplace_back(p[0], p[1], p[2]);
  CGAL::Surface_mesh<Kh::Point_3> m;
  CGAL::convex_hull_3(in.begin(), in.end(), m);
  if (m.number_of_faces() < 4 || CGAL::is_empty(m)) return false;
  std::map<CGAL::Surface_mesh<Kh::Point_3>::Vertex_index, Index> id;
  for (auto v : m.vertices()) {
    id[v] = static_cast<Index>(points.size());
    const auto& p = m.point(v);
    points.push_back({p.x(), p.y(), p.z()});
  }
  for (auto f : m.faces()) {
    std::vector<Index> t;
    for (auto v : m.vertices_around_face(m.halfedge(f))) t.push_back(id[v]);
    tris.push_back(t);
  }
  return true;
}
}  // namespace

FUNSHEET_PROP(ClassifyHullProps, DerivedExactIsValidOrNamesConflictsAndBeatsTheGreedy,
              {.min_shares = {{{"valences in the derived table"}, 0.20}},
               .default_cases = 300}) {
  // (A valence above the derived table, 9 or more: none in 300 hulls since the table reaches
  // valence 8, where 7-14 % were above valence 5. The conflict branch stays asserted; the
  // nonagonal pyramid of GenerateChain.ClassifyUsesTheSameChain is such a model.)
  const int n = *rc::gen::resize(rc::kNominalSize, rc::gen::inRange(5, 12));
  // (resize: rapidcheck scales inRange by the test size, which is 0 at first)
  const auto pts = *rc::gen::resize(100, rc::gen::container<std::vector<std::array<int, 3>>>(
      n, rc::gen::map(rc::gen::container<std::vector<int>>(3, rc::gen::inRange(0, 4)),
                      [](const std::vector<int>& v) { return std::array<int, 3>{v[0], v[1], v[2]}; })));
  std::vector<Vec3> points;
  std::vector<std::vector<Index>> tris;
  RC_PRE(hull_soup(pts, points, tris));
  BRep b;
  try {
    b = build_brep(points, tris, "hull", {}, false);
  } catch (const Error& e) {
    RC_DISCARD("degenerate hull");
  }
  int max_val = 0;
  for (const auto& v : b.vertices) max_val = std::max(max_val, v.valence());
  RC_TAG(max_val <= kMaxDerivedValence ? "valences in the derived table" : "a valence above it");
  // The greedy searches the paper's domain: compared on the same one.
  ExactResult ex = solve_exact(b, Rules::derived, Objective::changes, false, Domain::table);
  GreedyResult gr = solve_greedy(b, Rules::derived);
  if (gr.ended) RC_ASSERT(invalid_vertices(b, gr.types, Rules::derived).empty());
  if (ex.satisfiable) {
    RC_ASSERT(invalid_vertices(b, ex.types, Rules::derived).empty());
    if (gr.ended) RC_ASSERT(ex.cost <= objective_cost(b, gr.types, Objective::changes));
  } else {
    RC_ASSERT(!gr.ended);
    RC_ASSERT(!ex.conflict.empty());
    // A vertex above the derived table's valence is a conflict on its own.
    for (int v : ex.conflict)
      if (b.vertices[v].valence() > kMaxDerivedValence) RC_ASSERT(ex.conflict.size() == 1u);
  }
}
