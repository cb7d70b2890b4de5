// Paper Sect. 3.1 (curve and vertex types) and Sect. 3.3 (the greedy, cycles, cuts) on the
// paper's own examples (Fig. 12, Fig. 15) and minimal models for each vertex type.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "classify/report.hpp"
#include "classify_models.hpp"
#include "model/read_model.hpp"
#include "unit/plc_fixtures.hpp"

using namespace funsheet;
using namespace funsheet::classify;
namespace tmod = funsheet::testmodels;

namespace {

std::string house_path() { return std::string(FUNSHEET_SOURCE_DIR) + "/corpus/house.off"; }

int curve(const BRep& b, Index p, Index q) {
  int c = b.curve_between(p, q);
  EXPECT_GE(c, 0) << "no curve [" << p << "," << q << "]";
  return c;
}
std::string type_at(const BRep& b, Index point, const CurveTypes& t, Rules r = Rules::paper) {
  const VertexType* vt = vertex_type(b, b.vertex_at(point), t, r);
  return vt ? vt->name : "invalid";
}
// The set of curves (by sorted input ends) having type `type`.
std::set<std::pair<Index, Index>> curves_of_type(const BRep& b, const CurveTypes& t, int type) {
  std::set<std::pair<Index, Index>> s;
  for (std::size_t c = 0; c < b.curves.size(); ++c)
    if (t[c] == type) {
      Index p = b.curves[c].points.front(), q = b.curves[c].points.back();
      s.insert({std::min(p, q), std::max(p, q)});
    }
  return s;
}
double area(const std::vector<Vec3>& poly) {
  Vec3 n;
  for (std::size_t k = 0; k < poly.size(); ++k) n += cross(poly[k], poly[(k + 1) % poly.size()]);
  return norm(n) / 2;
}

// House labels (corpus/house.off): a..i = 0..8.
enum : Index { A, B, C, D, E, F, G, H, I };

}  // namespace

// ---- Sect. 3.1: the tables -----------------------------------------------------------

TEST(VertexTypes, PaperTableIsTheNineTypesOfSect31) {
  const auto& t = paper_vertex_types();
  ASSERT_EQ(t.size(), 9u);
  std::vector<std::string> names;
  for (const auto& x : t) names.push_back(x.name);
  EXPECT_EQ(names, (std::vector<std::string>{"V3A", "V3B", "V3C", "V3D", "V4A", "V4B", "V4C", "V4D", "V4E"}));
}

TEST(VertexTypes, ThreeValentTypesAreMultisets) {
  // "two adjacent Type 1 curves and one adjacent Type 2 curve": in any order.
  for (auto p : std::vector<std::vector<int>>{{1, 1, 2}, {1, 2, 1}, {2, 1, 1}})
    EXPECT_EQ(match_vertex_type(Rules::paper, p)->name, "V3B");
  EXPECT_EQ(match_vertex_type(Rules::paper, {2, 3, 3})->name, "V3D");
  EXPECT_EQ(match_vertex_type(Rules::paper, {3, 3, 3})->name, "V3C");
  EXPECT_EQ(match_vertex_type(Rules::paper, {1, 1, 3}), nullptr);  // the L's end: not in the paper
  EXPECT_EQ(match_vertex_type(Rules::paper, {1, 2, 2}), nullptr);
}

TEST(VertexTypes, FourValentTypesAreOppositePairs) {
  // "two opposite adjacent curves of Type 1 and the other two opposite of Type 2".
  EXPECT_EQ(match_vertex_type(Rules::paper, {1, 2, 1, 2})->name, "V4A");
  EXPECT_EQ(match_vertex_type(Rules::paper, {2, 1, 2, 1})->name, "V4A");
  EXPECT_EQ(match_vertex_type(Rules::paper, {1, 1, 2, 2}), nullptr);  // not opposite
  EXPECT_EQ(match_vertex_type(Rules::paper, {3, 1, 3, 1})->name, "V4B");
  EXPECT_EQ(match_vertex_type(Rules::paper, {1, 3, 3, 1}), nullptr);
  EXPECT_EQ(match_vertex_type(Rules::paper, {3, 2, 3, 2})->name, "V4C");
  EXPECT_EQ(match_vertex_type(Rules::paper, {2, 2, 3, 3}), nullptr);
  EXPECT_EQ(match_vertex_type(Rules::paper, {2, 2, 2, 2})->name, "V4D");
  EXPECT_EQ(match_vertex_type(Rules::paper, {3, 3, 3, 3})->name, "V4E");
  EXPECT_EQ(match_vertex_type(Rules::paper, {1, 1, 1, 1}), nullptr);
  EXPECT_EQ(match_vertex_type(Rules::paper, {2, 2, 2, 2, 2}), nullptr);  // valence 5: outside
}

TEST(DerivedTable, ContainsEveryPaperType) {
  for (const auto& t : paper_vertex_types()) {
    const VertexType* d = match_vertex_type(Rules::derived, t.pattern);
    ASSERT_NE(d, nullptr) << t.name << " not derived";
    EXPECT_EQ(d->name, t.name);
  }
}

TEST(DerivedTable, ContainsTheLEndAndThePaddedCorner) {
  // (3,1,1): the end of the extruded L's concave edge: 3 hexes (the 3 quadrants), the top
  // surface split by 2 mesh edges, its 3 link triangles a fan from the concave curve.
  const VertexType* l = match_vertex_type(Rules::derived, {3, 1, 1});
  ASSERT_NE(l, nullptr);
  EXPECT_EQ(l->hexes, 3);
  // (2,2,2): the padded cube corner: one interior link vertex, 3 triangles.
  const VertexType* p = match_vertex_type(Rules::derived, {2, 2, 2});
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->hexes, 3);
  EXPECT_EQ(match_vertex_type(Rules::derived, {1, 1, 1})->hexes, 1);  // Fig. 10
  EXPECT_EQ(match_vertex_type(Rules::derived, {1, 2, 1, 2})->hexes, 2);  // Fig. 11a
  EXPECT_EQ(match_vertex_type(Rules::derived, {2, 2, 2, 2})->hexes, 4);  // Fig. 11b
  EXPECT_EQ(match_vertex_type(Rules::derived, {3, 3, 3})->hexes, 7);  // 7 octants
}

TEST(DerivedTable, ExcludesOneHexPerCornerAtFourValentVertices) {
  // (1,1,1,1): each corner's only triangle holds the first link edges of both its sides;
  // capture then makes the apex of side i a link vertex on both sides i-1 and i+1, which
  // share no corner when n = 4. So no 4-valent vertex is a single hex (paper: >= n-2).
  EXPECT_EQ(match_vertex_type(Rules::derived, {1, 1, 1, 1}), nullptr);
  EXPECT_EQ(match_vertex_type(Rules::derived, {1, 1, 2, 2}), nullptr);
}

TEST(DerivedTable, ReachesValenceEightWithTheFanAndWithoutOneHexPerCorner) {
  // Valences 6 to 8 (the nightmare polycubes' 7- and 8-valent vertices) are derived too.
  for (int n = 5; n <= kMaxDerivedValence; ++n) {
    SCOPED_TRACE(n);
    ASSERT_FALSE(derived_vertex_types(n).empty());
    // (2,...,2): one interior link vertex (a mesh edge into the solid) and a fan of n
    // triangles round it, one per side: each corner in 2, each side's one triangle its apex.
    const VertexType* fan = match_vertex_type(Rules::derived, std::vector<int>(n, 2));
    ASSERT_NE(fan, nullptr);
    EXPECT_LE(fan->hexes, n);
    // (1,...,1): as at 4-valent vertices, the apex of side i would lie on sides i-1 and i+1,
    // which share no corner for n >= 4.
    EXPECT_EQ(match_vertex_type(Rules::derived, std::vector<int>(n, 1)), nullptr);
    for (const VertexType& t : derived_vertex_types(n)) EXPECT_EQ(t.pattern, canonical_cyclic(t.pattern));
  }
  EXPECT_TRUE(derived_vertex_types(kMaxDerivedValence + 1).empty());
}

// ---- Minimal models for the vertex types ------------------------------------------------

TEST(VertexTypesOnModels, CubeIsAllV3AAndNeedsNoChange) {
  BRep b = tmod::cube().brep();
  GreedyResult g = solve_greedy(b, Rules::paper);
  EXPECT_TRUE(g.ended);
  EXPECT_TRUE(g.trace.empty());
  for (Index p = 0; p < 8; ++p) EXPECT_EQ(type_at(b, p, g.types), "V3A");
}

TEST(VertexTypesOnModels, NotchedBoxInnerCornerIsV3C) {
  BRep b = tmod::notched_box().brep();
  CurveTypes t = initial_types(b);
  EXPECT_EQ(type_at(b, 7, t), "V3C");  // three concave curves, initially Type 3
  // The ends of the concave curves are (3,1,1): outside the paper's table, in the derived one.
  for (Index p : {9, 11, 13}) {
    EXPECT_EQ(type_at(b, p, t), "invalid");
    EXPECT_EQ(type_at(b, p, t, Rules::derived), "V3(1,1,3)");
  }
}

TEST(VertexTypesOnModels, PitApexIsV4E) {
  BRep b = tmod::pit_box().brep();
  CurveTypes t = initial_types(b);
  EXPECT_EQ(type_at(b, 12, t), "V4E");  // four concave curves
}

TEST(VertexTypesOnModels, HouseHasV4DV4AV3B) {
  BRep b = read_model(house_path());
  GreedyResult g = solve_greedy(b, Rules::paper);
  ASSERT_TRUE(g.ended);
  EXPECT_EQ(type_at(b, A, g.types), "V4D");
  for (Index p : {B, C, D, E}) EXPECT_EQ(type_at(b, p, g.types), "V4A");
  for (Index p : {F, G, H, I}) EXPECT_EQ(type_at(b, p, g.types), "V3B");
}

TEST(VertexTypesOnModels, HouseOptimumWithType3EavesHasV4BAndV4C) {
  // The optimum (p,q,r) = (2,1,3) of Fig15Exact below: eaves Type 3, [a,b],[a,d],[b,f],[d,h]
  // Type 2. At b and d: (2,3,2,3) = V4C; at c and e: (1,3,1,3) = V4B; a: V4A.
  BRep b = read_model(house_path());
  CurveTypes t(b.curves.size(), 1);
  for (auto [x, y] : std::vector<std::pair<Index, Index>>{{A, B}, {A, D}, {B, F}, {D, H}}) t[curve(b, x, y)] = 2;
  for (auto [x, y] : std::vector<std::pair<Index, Index>>{{B, C}, {C, D}, {D, E}, {B, E}}) t[curve(b, x, y)] = 3;
  EXPECT_EQ(type_at(b, B, t), "V4C");
  EXPECT_EQ(type_at(b, D, t), "V4C");
  EXPECT_EQ(type_at(b, C, t), "V4B");
  EXPECT_EQ(type_at(b, E, t), "V4B");
  EXPECT_EQ(type_at(b, A, t), "V4A");
  EXPECT_TRUE(invalid_vertices(b, t, Rules::paper).empty());
}

TEST(VertexTypesOnModels, NotchedBoxWithOneConcaveCurveType2HasV3D) {
  // Re-typing the concave curve [7,9] to 2: the inner corner is (2,3,3) = V3D and the end 9
  // is (2,1,1) = V3B.
  BRep b = tmod::notched_box().brep();
  CurveTypes t = initial_types(b);
  t[curve(b, 7, 9)] = 2;
  EXPECT_EQ(type_at(b, 7, t), "V3D");
  EXPECT_EQ(type_at(b, 9, t), "V3B");
}

TEST(Greedy, LoopsOnTheNotchedBoxWithThePapersTableWhereTheExactSolverSucceeds) {
  // The paper's table lacks (3,1,1): fixing the three ends of the concave curves one by one
  // pushes the conflict around the inner corner (V3D <-> (2,2,3)) and the assignment repeats;
  // the order-dependence the paper warns about. The exact solver, over the greedy's domain,
  // finds a valid assignment; none is buildable (corpus/README.md, notch.off): the solver's
  // default domain says so at classification, naming the concave corner and two neighbours.
  BRep b = tmod::notched_box().brep();
  GreedyResult g = solve_greedy(b, Rules::paper);
  EXPECT_FALSE(g.ended);
  EXPECT_NE(g.failure.find("loops"), std::string::npos) << g.failure;
  ExactResult ex = solve_exact(b, Rules::paper, Objective::changes, false, Domain::table);
  ASSERT_TRUE(ex.satisfiable);
  EXPECT_TRUE(invalid_vertices(b, ex.types, Rules::paper).empty());
  EXPECT_FALSE(in_domain(b, ex.types, Domain::buildable));
  ClassifyOptions o;
  o.solver = Solver::exact;
  Classification c = funsheet::classify::classify(b, o);
  EXPECT_FALSE(c.valid);
  EXPECT_TRUE(c.only_unbuildable);
  EXPECT_EQ(c.exact.conflict.size(), 3u);
  EXPECT_NE(plan_problem(c).find("no buildable assignment"), std::string::npos) << plan_problem(c);
}

// ---- Fig. 12: propagation along the pyramid's edge ------------------------------------------

TEST(Fig12, ApexConstraintPropagatesToTheBaseCorner) {
  BRep b = tmod::fig12_pyramid().brep();  // base 0..3, apex 4
  GreedyResult g = solve_greedy(b, Rules::paper);
  ASSERT_TRUE(g.ended);
  ASSERT_EQ(g.initial_queue.size(), 1u);  // only the 4-valent apex is invalid at first
  ASSERT_EQ(g.trace.size(), 1u);
  // Fixing the apex (two hexes, V4A) makes two opposite edges Type 2: [0,4] and [2,4]
  // (lexicographically first of the two symmetric choices).
  EXPECT_EQ(type_at(b, 4, g.types), "V4A");
  EXPECT_EQ(curves_of_type(b, g.types, 2), (std::set<std::pair<Index, Index>>{{0, 4}, {2, 4}}));
  // The 3-valent base corners at the ends of the Type 2 edges cannot be one hex any more.
  EXPECT_EQ(type_at(b, 0, g.types), "V3B");
  EXPECT_EQ(type_at(b, 2, g.types), "V3B");
  EXPECT_EQ(type_at(b, 1, g.types), "V3A");
  EXPECT_EQ(type_at(b, 3, g.types), "V3A");
  // One open cycle 0-4-2, closed on the base by the virtual curve 0-2; its cut is the
  // triangle through the apex and the base diagonal.
  Decomposition dec = decompose(b, g.types);
  ASSERT_EQ(dec.cycles.size(), 1u);
  ASSERT_EQ(dec.virtual_curves.size(), 1u);
  EXPECT_EQ(dec.virtual_curves[0].kind, "surface");
  ASSERT_EQ(dec.cuts.size(), 1u);
  ASSERT_EQ(dec.cuts[0].polygons.size(), 1u);
  EXPECT_EQ(dec.cuts[0].polygons[0].size(), 3u);
  // Area of triangle (0,0,0), (2,2,0), (1,1,1.5): base 2*sqrt(2), height 1.5.
  EXPECT_NEAR(area(dec.cuts[0].polygons[0]), 0.5 * 2 * std::sqrt(2.0) * 1.5, 1e-9);
  // 5 fun sheets: the two pairs of side faces glued across the Type 2 edges, the base
  // (level 1), and two level 3 sheets along the cut.
  int l1 = 0, l3 = 0;
  for (const auto& s : dec.fun_sheets) (s.level == 1 ? l1 : l3) += 1;
  EXPECT_EQ(l1, 3);
  EXPECT_EQ(l3, 2);
}

// ---- Fig. 15: the greedy, step by step -------------------------------------------------------

TEST(Fig15, GreedyReproducesThePapersSequence) {
  BRep b = read_model(house_path());
  GreedyResult g = solve_greedy(b, Rules::paper);
  auto pts = [&](const std::vector<int>& vs) {
    std::vector<Index> p;
    for (int v : vs) p.push_back(b.vertices[v].point);
    return p;
  };
  auto changed = [&](const GreedyStep& s) {
    std::set<std::pair<Index, Index>> out;
    for (const auto& ch : s.changes) {
      Index p = b.curves[ch.curve].points.front(), q = b.curves[ch.curve].points.back();
      out.insert({std::min(p, q), std::max(p, q)});
      EXPECT_EQ(ch.to, 2);
    }
    return out;
  };
  using S = std::set<std::pair<Index, Index>>;
  // "none of the 4-valent vertices match ...: Vi = {a, b, c, d, e}"
  EXPECT_EQ(pts(g.initial_queue), (std::vector<Index>{A, B, C, D, E}));
  ASSERT_EQ(g.trace.size(), 6u);
  // 1. a: two opposite curves become Type 2 -> V4A; "Vi = {b, d, c, e}".
  EXPECT_EQ(b.vertices[g.trace[0].vertex].point, A);
  EXPECT_EQ(changed(g.trace[0]), (S{{A, B}, {A, D}}));
  EXPECT_EQ(g.trace[0].type, "V4A");
  EXPECT_EQ(pts(g.trace[0].queue), (std::vector<Index>{B, D, C, E}));
  // 2. b: [b, f] -> V4A; "Vi is then {d, c, e}".
  EXPECT_EQ(b.vertices[g.trace[1].vertex].point, B);
  EXPECT_EQ(changed(g.trace[1]), (S{{B, F}}));
  EXPECT_EQ(g.trace[1].type, "V4A");
  EXPECT_EQ(pts(g.trace[1].queue), (std::vector<Index>{D, C, E}));
  // 3. d: [d, h]; "Vi = {c, e}".
  EXPECT_EQ(b.vertices[g.trace[2].vertex].point, D);
  EXPECT_EQ(changed(g.trace[2]), (S{{D, H}}));
  EXPECT_EQ(pts(g.trace[2].queue), (std::vector<Index>{C, E}));
  // 4. c: [a, c] and [c, g] (not [b, c], [c, d]); "Vi = {a, e} since a is no longer valid".
  EXPECT_EQ(b.vertices[g.trace[3].vertex].point, C);
  EXPECT_EQ(changed(g.trace[3]), (S{{A, C}, {C, G}}));
  EXPECT_EQ(g.trace[3].newly_invalid, 1);  // a
  EXPECT_EQ(pts(g.trace[3].queue), (std::vector<Index>{A, E}));
  // 5. a: [a, e] -> V4D; "Vi is reduced to {e}".
  EXPECT_EQ(b.vertices[g.trace[4].vertex].point, A);
  EXPECT_EQ(changed(g.trace[4]), (S{{A, E}}));
  EXPECT_EQ(g.trace[4].type, "V4D");
  EXPECT_EQ(pts(g.trace[4].queue), (std::vector<Index>{E}));
  // 6. e: [e, i].
  EXPECT_EQ(b.vertices[g.trace[5].vertex].point, E);
  EXPECT_EQ(changed(g.trace[5]), (S{{E, I}}));
  EXPECT_TRUE(g.trace[5].queue.empty());
  ASSERT_TRUE(g.ended);
  EXPECT_EQ(curves_of_type(b, g.types, 2),
            (S{{A, B}, {A, C}, {A, D}, {A, E}, {B, F}, {C, G}, {D, H}, {E, I}}));
  EXPECT_TRUE(curves_of_type(b, g.types, 3).empty());
}

TEST(Fig15, TwoOpenCyclesClosedOnTheBottomAndTheirCuts) {
  BRep b = read_model(house_path());
  GreedyResult g = solve_greedy(b, Rules::paper);
  Decomposition dec = decompose(b, g.types);
  ASSERT_EQ(dec.cycles.size(), 2u);
  std::vector<std::vector<Index>> cyc;
  for (const auto& cy : dec.cycles) {
    EXPECT_FALSE(cy.closed);
    std::vector<Index> p;
    for (int v : cy.vertices) p.push_back(b.vertices[v].point);
    cyc.push_back(p);
  }
  // "the first one starts in vertex f to end in vertex h, the latter one starts in vertex g
  // to end in vertex i"
  EXPECT_EQ(cyc[0], (std::vector<Index>{F, B, A, D, H}));
  EXPECT_EQ(cyc[1], (std::vector<Index>{G, C, A, E, I}));
  // "their end vertices are on the same geometric surface": the bottom.
  const int bottom = b.curves[curve(b, F, G)].surfaces[0] == b.curves[curve(b, F, I)].surfaces[0] ||
                             b.curves[curve(b, F, G)].surfaces[0] == b.curves[curve(b, F, I)].surfaces[1]
                         ? b.curves[curve(b, F, G)].surfaces[0]
                         : b.curves[curve(b, F, G)].surfaces[1];
  ASSERT_EQ(dec.virtual_curves.size(), 2u);
  for (const auto& vc : dec.virtual_curves) {
    EXPECT_EQ(vc.kind, "surface");
    EXPECT_EQ(vc.surface, bottom);
  }
  // Each cut is the pentagon of its cycle in the vertical diagonal plane: a rectangle
  // 2*sqrt(2) x 1 (walls) plus a triangle of base 2*sqrt(2) and height 1 (roof).
  ASSERT_EQ(dec.cuts.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    ASSERT_EQ(dec.cuts[k].polygons.size(), 1u);
    const auto& poly = dec.cuts[k].polygons[0];
    EXPECT_EQ(poly.size(), 5u);
    std::set<std::array<double, 3>> got, want;
    for (const Vec3& p : poly) got.insert({p.x + 0.0, p.y + 0.0, p.z + 0.0});
    for (Index p : cyc[k]) want.insert({b.points[p].x, b.points[p].y, b.points[p].z});
    EXPECT_EQ(got, want);
    EXPECT_NEAR(area(poly), 2 * std::sqrt(2.0) + std::sqrt(2.0), 1e-9);
  }
  // Fun sheets: roof, walls, bottom (level 1), two level 3 sheets per cut.
  int l1 = 0, l3 = 0;
  for (const auto& s : dec.fun_sheets) {
    if (s.level == 1) {
      ++l1;
      EXPECT_TRUE(s.surfaces.size() == 4 || s.surfaces == std::vector<int>{bottom});
    }
    if (s.level == 3) ++l3;
  }
  EXPECT_EQ(l1, 3);
  EXPECT_EQ(l3, 4);
}

// ---- The exact solver on Fig. 15 -------------------------------------------------------------
//
// At a 4-valent vertex every type of the paper's table gives opposite curves equal types, so
// on the house: [a,b] = [a,d] = [b,f] = [d,h] =: p (at a, b, d), [a,c] = [a,e] = [c,g] =
// [e,i] =: q, and the four eaves [b,c] = [c,d] = [d,e] = [e,b] =: r (at b, c, d, e). a needs
// (p,q) != (1,1), b needs (p,r) != (1,1), c needs (q,r) != (1,1): at least two of p, q, r
// differ from 1, each costing 4 changes: optimum 8. p = 3 (or q = 3) makes the bottom corner
// (3,1,1), invalid, so p, q are in {1, 2}; r = 3 is allowed (V4B (1,3) / V4C (2,3) at the
// eaves). Optimal (p,q,r): (2,2,1) [the paper's], (2,1,2), (2,1,3), (1,2,2), (1,2,3): five.
// Those are the paper's domain (Type 3 on any curve). Every curve of the house is convex, where
// Type 3 cannot be built (its surfaces do not enter the solid): in the buildable domain r = 3
// is gone and three optima remain.

// The house's assignments with (p, q, r) on the three groups of curves named above, every
// other curve Type 1.
static std::set<CurveTypes> house_assignments(const BRep& b, const std::vector<std::array<int, 3>>& pqr) {
  std::set<CurveTypes> out;
  for (auto [p, q, e] : pqr) {
    CurveTypes t(b.curves.size(), 1);
    for (auto [x, y] : std::vector<std::pair<Index, Index>>{{A, B}, {A, D}, {B, F}, {D, H}}) t[curve(b, x, y)] = p;
    for (auto [x, y] : std::vector<std::pair<Index, Index>>{{A, C}, {A, E}, {C, G}, {E, I}}) t[curve(b, x, y)] = q;
    for (auto [x, y] : std::vector<std::pair<Index, Index>>{{B, C}, {C, D}, {D, E}, {B, E}}) t[curve(b, x, y)] = e;
    out.insert(t);
  }
  return out;
}

TEST(Fig15Exact, FewestChangesIsEightWithFiveOptima) {
  BRep b = read_model(house_path());
  ExactResult r = solve_exact(b, Rules::paper, Objective::changes, true, Domain::table);
  ASSERT_TRUE(r.satisfiable);
  EXPECT_EQ(r.cost, 8);
  const std::set<CurveTypes> want = house_assignments(b, {{2, 2, 1}, {2, 1, 2}, {2, 1, 3}, {1, 2, 2}, {1, 2, 3}});
  EXPECT_EQ(std::set<CurveTypes>(r.solutions.begin(), r.solutions.end()), want);
  EXPECT_FALSE(r.truncated);
}

TEST(Fig15Exact, ThreeOfTheFiveOptimaAreBuildable) {
  BRep b = read_model(house_path());
  ExactResult r = solve_exact(b, Rules::paper, Objective::changes, true);  // Domain::buildable
  ASSERT_TRUE(r.satisfiable);
  EXPECT_EQ(r.cost, 8);
  const std::set<CurveTypes> want = house_assignments(b, {{2, 2, 1}, {2, 1, 2}, {1, 2, 2}});
  EXPECT_EQ(std::set<CurveTypes>(r.solutions.begin(), r.solutions.end()), want);
  // And the two left out are exactly the ones the generator cannot build.
  ExactResult all = solve_exact(b, Rules::paper, Objective::changes, true, Domain::table);
  for (const CurveTypes& t : all.solutions) {
    ClassifyOptions o;
    const std::string why = plan_problem(classification_of(b, t, o));
    EXPECT_EQ(want.count(t) == 1, why.empty()) << why;
  }
}

// Angles: dihedrals 120 (roof ridges), 135 (eaves), 90 (walls, bottom). Cost |d/t - 90|:
// ridge 30 for t = 1 or 2, eave 45/22.5/45 for t = 1/2/3, wall 0/45/60. With p, q, r as
// above: r = 2 (22.5 each, 90) and one of p, q = 2 (two walls at 45: 90, ridges 30 either
// way: 120): 300, reached by (p,q,r) = (2,1,2) and (1,2,2). The paper's (2,2,1) costs 480.
TEST(Fig15Exact, AnglesOptimumIs300) {
  BRep b = read_model(house_path());
  ExactResult r = solve_exact(b, Rules::paper, Objective::angles, true);
  ASSERT_TRUE(r.satisfiable);
  EXPECT_NEAR(r.cost, 300, 1e-9);
  EXPECT_EQ(r.solutions.size(), 2u);
  GreedyResult g = solve_greedy(b, Rules::paper);
  EXPECT_NEAR(objective_cost(b, g.types, Objective::angles), 480, 1e-9);
}

// ---- Rules and conflicts ------------------------------------------------------------------

TEST(Conflicts, FiveValentApexHasNoPaperTypeButADerivedOne) {
  // Pentagonal pyramid: apex = point 5, valence 5.
  std::vector<std::array<double, 2>> pent;
  for (int k = 0; k < 5; ++k) pent.push_back({std::cos(2 * M_PI * k / 5), std::sin(2 * M_PI * k / 5)});
  BRep b = tmod::pyramid(pent, {0, 0, 1}).brep();
  ExactResult r = solve_exact(b, Rules::paper, Objective::changes);
  EXPECT_FALSE(r.satisfiable);
  ASSERT_EQ(r.conflict.size(), 1u);
  EXPECT_EQ(b.vertices[r.conflict[0]].point, 5);
  GreedyResult g = solve_greedy(b, Rules::paper);
  EXPECT_FALSE(g.ended);
  EXPECT_NE(g.failure.find("matches no vertex type"), std::string::npos);
  ExactResult d = solve_exact(b, Rules::derived, Objective::changes);
  EXPECT_TRUE(d.satisfiable);
  EXPECT_TRUE(invalid_vertices(b, d.types, Rules::derived).empty());
}

TEST(Rules, ExtrudedLPaperGreedyMakesTheConcaveEdgeType2) {
  // The paper's table lacks (3,1,1): fixing the lower end changes the concave edge to Type 2
  // (one change, both ends become V3B, nothing else breaks).
  BRep b = tmod::extruded_l().brep();
  GreedyResult g = solve_greedy(b, Rules::paper);
  ASSERT_TRUE(g.ended);
  EXPECT_EQ(g.trace.size(), 1u);
  EXPECT_EQ(curves_of_type(b, g.types, 2), (std::set<std::pair<Index, Index>>{{3, 9}}));
  EXPECT_EQ(type_at(b, 3, g.types), "V3B");
  EXPECT_EQ(type_at(b, 9, g.types), "V3B");
  // The chain is the single straight curve: cut by the plane through it bisecting its 270
  // degree dihedral (walls with normals +x and +y: the plane x = y), which meets the L in
  // the rectangle from (0,0) to (1,1), height 1: area sqrt(2).
  Decomposition dec = decompose(b, g.types);
  ASSERT_EQ(dec.cuts.size(), 1u);
  ASSERT_EQ(dec.cuts[0].polygons.size(), 1u);
  EXPECT_EQ(dec.cuts[0].polygons[0].size(), 4u);
  EXPECT_NEAR(area(dec.cuts[0].polygons[0]), std::sqrt(2.0), 1e-9);
  for (const Vec3& p : dec.cuts[0].polygons[0]) EXPECT_NEAR(p.x, p.y, 1e-12);
}

TEST(Rules, ExtrudedLDerivedKeepsType3AndExtendsBothWalls) {
  BRep b = tmod::extruded_l().brep();
  GreedyResult g = solve_greedy(b, Rules::derived);
  ASSERT_TRUE(g.ended);
  EXPECT_TRUE(g.trace.empty());  // (3,1,1) is derived: the initial assignment is valid
  Decomposition dec = decompose(b, g.types);
  // Each wall at the concave edge continues across the L: a unit square (x = 1 or y = 1).
  ASSERT_EQ(dec.cuts.size(), 2u);
  for (const auto& cut : dec.cuts) {
    EXPECT_EQ(cut.kind, "extension");
    ASSERT_EQ(cut.polygons.size(), 1u);
    EXPECT_EQ(cut.polygons[0].size(), 4u);
    EXPECT_NEAR(area(cut.polygons[0]), 1.0, 1e-9);
  }
  // 6 level 1 + 2 level 2 + 2 level 3 (corpus/README.md).
  int l[4] = {0, 0, 0, 0};
  for (const auto& s : dec.fun_sheets) ++l[s.level];
  EXPECT_EQ(l[1], 6);
  EXPECT_EQ(l[2], 2);
  EXPECT_EQ(l[3], 2);
}

TEST(Rules, ZProfileDerivedExtensionsFacingEachOtherShareTheirFaces) {
  // Both concave curves keep Type 3 ((3,1,1) is derived). Each wall continues across the other
  // bar (x = 7 up to y = 8, x = 3 down to y = 0: 4 x 1 each); both faces y = 4 continue over
  // the bars' overlap [3,7] x [0,1] at y = 4, from either side: the same rectangle of area 4,
  // once with normal -y (the face at x in [7,10]) and once with +y (x in [0,3]). The second
  // lies on the first's faces. Fun sheets, by hand: level 1 the bottom, the top, y = 0,
  // x = 10, y = 8 and x = 0 (6); level 2 the four faces at the concave curves with their
  // extensions (4); level 3 the outer side of the two wall extensions (2). The y = 4 cuts
  // have none of their own: each one's "+" side holds the other face's level 2 sheet, which
  // reaches the curve at its far end (Sect. 3.1: locally a level 3 and a level 2 sheet are
  // alike).
  BRep b = tmod::z_profile().brep();
  GreedyResult g = solve_greedy(b, Rules::derived);
  ASSERT_TRUE(g.ended);
  EXPECT_TRUE(g.trace.empty());
  EXPECT_EQ(g.types[curve(b, 2, 10)], 3);
  EXPECT_EQ(g.types[curve(b, 6, 14)], 3);
  Decomposition dec = decompose(b, g.types);
  ASSERT_EQ(dec.cuts.size(), 4u);
  std::vector<int> on_y4;
  for (std::size_t k = 0; k < dec.cuts.size(); ++k) {
    const Cut& cut = dec.cuts[k];
    EXPECT_EQ(cut.kind, "extension");
    EXPECT_TRUE(cut.problem.empty()) << cut.problem;
    ASSERT_EQ(cut.polygons.size(), 1u);
    EXPECT_NEAR(area(cut.polygons[0]), 4.0, 1e-9);
    if (std::abs(std::abs(cut.normal.y) - 1) < 1e-12) on_y4.push_back(static_cast<int>(k));
  }
  ASSERT_EQ(on_y4.size(), 2u);
  const Cut &first = dec.cuts[on_y4[0]], &second = dec.cuts[on_y4[1]];
  EXPECT_NEAR(first.normal.y, -second.normal.y, 1e-12);
  EXPECT_EQ(first.faces_of, -1);
  EXPECT_EQ(second.faces_of, on_y4[0]);
  int l[4] = {0, 0, 0, 0};
  for (const auto& s : dec.fun_sheets) {
    ++l[s.level];
    if (s.level != 3) continue;
    for (int k : s.cuts) EXPECT_TRUE(k != on_y4[0] && k != on_y4[1]) << "a level 3 sheet on the y = 4 cut " << k;
  }
  EXPECT_EQ(l[1], 6);
  EXPECT_EQ(l[2], 4);
  EXPECT_EQ(l[3], 2);
}

TEST(Rules, NotchedBoxDerivedExtensionsAreLShapes) {
  BRep b = tmod::notched_box().brep();
  GreedyResult g = solve_greedy(b, Rules::derived);
  ASSERT_TRUE(g.ended);
  EXPECT_TRUE(g.trace.empty());
  Decomposition dec = decompose(b, g.types);
  // Each notch face's plane (x, y or z = 1) meets the interior in [0,2]^2 minus the notch
  // face [1,2]^2: an L of 3 unit squares, 6 corners; found from both of its concave curves,
  // kept once.
  ASSERT_EQ(dec.cuts.size(), 3u);
  for (const auto& cut : dec.cuts) {
    ASSERT_EQ(cut.polygons.size(), 1u);
    EXPECT_EQ(cut.polygons[0].size(), 6u);
    EXPECT_NEAR(area(cut.polygons[0]), 3.0, 1e-9);
  }
}

// ---- CLI -------------------------------------------------------------------------------

namespace {
// stderr goes to a file named after the running test (ctest runs tests in parallel).
std::string err_path() {
  return ::testing::TempDir() + "cls_err_" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt";
}
int run(const std::string& args, std::string* out) {
  std::string cmd = std::string(FUNSHEET_BIN) + " " + args + " 2>" + err_path();
  FILE* p = popen(cmd.c_str(), "r");
  std::string s;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) s.append(buf, n);
  int rc = pclose(p);
  if (out) *out = s;
  return WEXITSTATUS(rc);
}
}  // namespace

TEST(ClassifyCli, JsonOfTheHouse) {
  std::string out;
  ASSERT_EQ(run("classify " + house_path() + " --json --trace", &out), 0);
  auto j = nlohmann::json::parse(out);
  EXPECT_TRUE(j["valid"].get<bool>());
  EXPECT_EQ(j["changes"], 8);
  ASSERT_EQ(j["vertices"].size(), 9u);
  for (const auto& v : j["vertices"]) {
    if (v["index"] == A) { EXPECT_EQ(v["type"], "V4D"); }
    if (v["index"] == F) { EXPECT_EQ(v["type"], "V3B"); }
    EXPECT_TRUE(v["valid"].get<bool>());
  }
  ASSERT_EQ(j["curves"].size(), 16u);
  for (const auto& cu : j["curves"]) {
    auto ends = cu["ends"].get<std::vector<int>>();
    std::sort(ends.begin(), ends.end());
    if (ends == std::vector<int>{A, B}) { EXPECT_EQ(cu["type"], 2); }
    if (ends == std::vector<int>{B, C}) { EXPECT_EQ(cu["type"], 1); }
    EXPECT_TRUE(cu["convex"].get<bool>());
  }
  EXPECT_EQ(j["cycles"].size(), 2u);
  EXPECT_EQ(j["virtual_curves"].size(), 2u);
  EXPECT_EQ(j["cuts"].size(), 2u);
  EXPECT_EQ(j["fun_sheets"].size(), 7u);
  ASSERT_EQ(j["trace"].size(), 6u);
  EXPECT_EQ(j["trace"][3]["vertex"], C);
}

TEST(ClassifyCli, ExactAllListsTheThreeBuildableOptimaAndTheTablesFive) {
  std::string out;
  ASSERT_EQ(run("classify " + house_path() + " --json --solver exact --all", &out), 0);
  auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["cost"], 8);
  EXPECT_EQ(j["domain"], "buildable");
  EXPECT_EQ(j["solutions"].size(), 3u);
  ASSERT_EQ(run("classify " + house_path() + " --json --solver exact --all --domain table", &out), 0);
  j = nlohmann::json::parse(out);
  EXPECT_EQ(j["cost"], 8);
  EXPECT_EQ(j["domain"], "table");
  EXPECT_EQ(j["solutions"].size(), 5u);
}

TEST(ClassifyCli, BadInputIsOneLineAndExit2) {
  std::string bad = ::testing::TempDir() + "cls_bad.off";
  std::ofstream(bad) << "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n";
  EXPECT_EQ(run("classify " + bad, nullptr), 2);
  std::ifstream err(err_path());
  std::string line, rest;
  std::getline(err, line);
  EXPECT_NE(line.find(bad), std::string::npos) << line;
  EXPECT_FALSE(std::getline(err, rest) && !rest.empty());
  EXPECT_EQ(run("classify " + house_path() + " --objective fastest", nullptr), 2);
  EXPECT_EQ(run("classify " + house_path() + " --all", nullptr), 2);
}

TEST(ClassifyCli, NoValidAssignmentNamesTheConflictAndExits1) {
  std::string five = ::testing::TempDir() + "cls_five.off";
  {
    std::ofstream o(five);
    o << "OFF\n6 6 0\n";
    for (int k = 0; k < 5; ++k) o << std::cos(2 * M_PI * k / 5) << " " << std::sin(2 * M_PI * k / 5) << " 0\n";
    o << "0 0 1\n5 4 3 2 1 0\n";
    for (int k = 0; k < 5; ++k) o << "3 " << k << " " << (k + 1) % 5 << " 5\n";
  }
  std::string out;
  EXPECT_EQ(run("classify " + five + " --solver exact --json", &out), 1);
  auto j = nlohmann::json::parse(out);
  EXPECT_FALSE(j["valid"].get<bool>());
  EXPECT_EQ(j["conflict"], nlohmann::json::array({5}));
}

TEST(Cuts, BisectingCutsOfTheNonsweepablePartMeetTheBoundaryAwayFromTheOtherGroove) {
  // corpus/nonsweepable.off under the paper's table: the four concave curves become Type 2
  // (single straight chains, cut through the curve). The bisecting plane of the top
  // groove's curve at y = 1, z = 2 (walls with normals +y and +z) is z = y + 1: it reaches
  // the face y = 0 at z = 1, exactly along the bottom groove's edge (1,0,1)-(2,0,1), so the
  // model vertices (1,0,1) and (2,0,1) would lie inside the cut's bottom edge. The cut is
  // then turned about its curve: it must still contain the curve, meet no model vertex
  // inside an edge, and lie strictly above z = 1 at y = 0.
  BRep b = read_model(std::string(FUNSHEET_SOURCE_DIR) + "/corpus/nonsweepable.off");
  GreedyResult g = solve_greedy(b, Rules::paper);
  ASSERT_TRUE(g.ended) << g.failure;
  Decomposition dec = decompose(b, g.types);
  ASSERT_TRUE(dec.problems.empty()) << dec.problems.front();
  ASSERT_EQ(dec.cuts.size(), 4u);
  const double tol = 1e-9;
  for (const Cut& cut : dec.cuts) {
    ASSERT_EQ(cut.polygons.size(), 1u);
    const auto& q = cut.polygons[0];
    // the cut's curve: both its ends are corners of the polygon
    const auto& c = b.curves[dec.cycles[cut.cycle].curves.front()];
    for (int e = 0; e < 2; ++e) {
      const Vec3& p = b.points[b.vertices[c.vertices[e]].point];
      EXPECT_TRUE(std::any_of(q.begin(), q.end(), [&](const Vec3& x) { return norm(x - p) < tol; }));
    }
    for (const auto& v : b.vertices) {
      const Vec3& p = b.points[v.point];
      for (size_t k = 0; k < q.size(); ++k) {
        const Vec3 &a = q[k], &d = q[(k + 1) % q.size()];
        if (norm(p - a) < tol || norm(p - d) < tol) continue;
        const double u = dot(p - a, d - a) / dot(d - a, d - a);
        EXPECT_FALSE(u > 0 && u < 1 && norm(a + (d - a) * u - p) < tol)
            << "model point " << v.point << " lies inside an edge of the cut of cycle " << cut.cycle;
      }
    }
  }
  // the cut of the top groove's curve y = 1, z = 2 lands on y = 0 above the bottom groove
  bool seen = false;
  for (const Cut& cut : dec.cuts)
    for (const Vec3& p : cut.polygons[0])
      if (std::abs(p.y) < tol && p.z > 1.5 && std::any_of(cut.polygons[0].begin(), cut.polygons[0].end(), [](const Vec3& x) {
            return std::abs(x.y - 1) < 1e-9 && std::abs(x.z - 2) < 1e-9;
          })) {
        seen = true;
        EXPECT_GT(p.z, 1 + 1e-6);
        EXPECT_LT(p.z, 2 - 1e-6);
      }
  EXPECT_TRUE(seen);
}

TEST(Cuts, NonsweepableCutsDoNotDependOnARigidMotion) {
  // The same part under two rigid motions of scripts/measure-robustness (seeds 1 and 6).
  // Moved in doubles, a bisecting plane's section through the model vertices (1,0,1),
  // (2,0,1) (or (0,2,2)) gets them as extra, doubled corners or not depending on rounding;
  // the cut must be judged on its shape (polygon_shape in cycles.cpp), so each is turned as
  // in the unmoved model. Found by the motions: before, seeds 1 and 6 kept a 45 degree cut
  // running into the other groove (68 blocks with a doublet, or Def. 14 failing after step
  // 4). A rigid motion keeps areas: the moved cuts have the unmoved cuts' areas.
  BRep b = read_model(std::string(FUNSHEET_SOURCE_DIR) + "/corpus/nonsweepable.off");
  auto cut_areas = [](const BRep& m) {
    GreedyResult g = solve_greedy(m, Rules::paper);
    EXPECT_TRUE(g.ended) << g.failure;
    Decomposition dec = decompose(m, g.types);
    EXPECT_TRUE(dec.problems.empty()) << (dec.problems.empty() ? "" : dec.problems.front());
    std::vector<double> a;
    for (const Cut& cut : dec.cuts)
      for (const auto& q : cut.polygons) a.push_back(funsheet::testing::polygon_area(q));
    std::sort(a.begin(), a.end());
    return a;
  };
  const std::vector<double> unmoved = cut_areas(b);
  ASSERT_EQ(unmoved.size(), 4u);
  const funsheet::testing::RigidMotion motions[] = {
      {-0.7614254721996337, 0.534665321648191, -0.3651852686877739, 0.03168538536675242,
       {-4.898619485211566, -0.09129825816118142, -1.010178704225238}},
      {-0.4089257602173393, 0.1985941561804076, 0.08362900219698843, -0.8867616781036487,
       {-4.7675703411068415, -9.99096570229858, 3.2563712576753527}}};
  for (const auto& move : motions) {
    std::vector<Vec3> P;
    for (const Vec3& p : b.points) P.push_back(move(p));
    const std::vector<double> moved = cut_areas(build_brep(P, b.polygons, "nonsweepable moved"));
    ASSERT_EQ(moved.size(), unmoved.size());
    for (size_t k = 0; k < moved.size(); ++k) EXPECT_NEAR(moved[k], unmoved[k], 1e-9) << "cut area " << k;
  }
}
