// Properties of the classification solvers (Sect. 3.3) over random 3-, 4- and higher-valent
// models: extrusions and frusta of random star-shaped polygons, pyramids and bipyramids,
// boxes with a random corner notch, U-shaped extrusions. Each case tags its model kind and
// outcome, and each kind must show up (coverage.hpp).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <set>

#include "classify/cycles.hpp"
#include "classify/report.hpp"
#include "coverage.hpp"
#include "classify_models.hpp"

using namespace funsheet;
using namespace funsheet::classify;
namespace tmod = funsheet::testmodels;

namespace {

// A star-shaped polygon around the origin: n points at jittered angles (each gap < pi, so
// the origin is in its kernel) and random radii; counter-clockwise.
rc::Gen<std::vector<std::array<double, 2>>> star_polygon(int min_n, int max_n) {
  return rc::gen::mapcat(rc::gen::inRange(min_n, max_n + 1), [](int n) {
    return rc::gen::map(rc::gen::container<std::vector<std::pair<int, int>>>(
                            n, rc::gen::pair(rc::gen::inRange(-20, 21), rc::gen::inRange(5, 21))),
                        [n](const std::vector<std::pair<int, int>>& r) {
                          std::vector<std::array<double, 2>> p;
                          for (int k = 0; k < n; ++k) {
                            double ang = 2 * M_PI * (k + r[k].first / 100.0) / n;
                            double rad = r[k].second / 10.0;
                            p.push_back({rad * std::cos(ang), rad * std::sin(ang)});
                          }
                          return p;
                        });
  });
}

bool gen_coin() { return *rc::gen::resize(rc::kNominalSize, rc::gen::inRange(0, 2)) == 1; }

enum class Kind { extrusion, frustum, pyramid, bipyramid, notch, ushape };

rc::Gen<tmod::Soup> model_of(Kind kind, int max_valence) {
  switch (kind) {
    case Kind::extrusion:
      return rc::gen::map(rc::gen::pair(star_polygon(3, 8), rc::gen::inRange(2, 20)), [](auto a) {
        return tmod::extrusion(a.first, a.second / 10.0);
      });
    case Kind::frustum:
      return rc::gen::map(rc::gen::tuple(star_polygon(3, 7), rc::gen::inRange(2, 20), rc::gen::inRange(4, 9)),
                          [](auto a) {
                            return tmod::extrusion(std::get<0>(a), std::get<1>(a) / 10.0, std::get<2>(a) / 10.0);
                          });
    case Kind::pyramid:
      return rc::gen::map(rc::gen::pair(star_polygon(3, max_valence), rc::gen::inRange(3, 30)), [](auto a) {
        return tmod::pyramid(a.first, {0, 0, a.second / 10.0});
      });
    case Kind::bipyramid:
      return rc::gen::map(rc::gen::tuple(star_polygon(3, max_valence), rc::gen::inRange(3, 30), rc::gen::inRange(3, 30)),
                          [](auto a) {
                            return tmod::pyramid(std::get<0>(a), {0, 0, std::get<1>(a) / 10.0}, true,
                                                 {0, 0, -std::get<2>(a) / 10.0});
                          });
    case Kind::notch:
      // The notched box of the spec with coordinates 0 / 1 / 2 mapped to 0 / cut / size.
      return rc::gen::map(rc::gen::container<std::vector<int>>(6, rc::gen::inRange(2, 10)), [](const std::vector<int>& r) {
        tmod::Soup s = tmod::notched_box();
        for (Vec3& p : s.points) {
          double full[3] = {1.0 * (r[0] + r[3]), 1.0 * (r[1] + r[4]), 1.0 * (r[2] + r[5])};
          double cut[3] = {1.0 * r[0], 1.0 * r[1], 1.0 * r[2]};
          double* c[3] = {&p.x, &p.y, &p.z};
          for (int k = 0; k < 3; ++k) *c[k] = *c[k] == 0 ? 0 : (*c[k] == 1 ? cut[k] : full[k]);
        }
        return s;
      });
    case Kind::ushape:
    default:
      return rc::gen::map(rc::gen::container<std::vector<int>>(5, rc::gen::inRange(1, 10)), [](const std::vector<int>& r) {
        // A rectangle [0, w] x [0, hgt] with a slot [a, a + sw] x [d, hgt] cut from its top.
        double a = r[0], sw = r[1], w = a + sw + r[2], d = r[3], hgt = d + r[4];
        return tmod::extrusion({{{0, 0}}, {{w, 0}}, {{w, hgt}}, {{a + sw, hgt}}, {{a + sw, d}}, {{a, d}}, {{a, hgt}}, {{0, hgt}}},
                               2.5);
      });
  }
}

const char* name(Kind k) {
  static const char* names[] = {"extrusion", "frustum", "pyramid", "bipyramid", "notch", "ushape"};
  return names[static_cast<int>(k)];
}

/// One of the six kinds, each with the same odds, its sizes drawn at the nominal size
/// (rapidcheck scales inRange by the case size, which is 0 at first); tagged.
tmod::Soup any_model(int max_valence) {
  const Kind k = static_cast<Kind>(*rc::gen::resize(rc::kNominalSize, rc::gen::inRange(0, 6)));
  RC_TAG(std::string("model: ") + name(k));
  return *rc::gen::resize(rc::kNominalSize, model_of(k, max_valence));
}

/// Each kind in >= 5 % of the cases (1/6 expected).
std::vector<test::MinShare> every_kind() {
  std::vector<test::MinShare> v;
  for (int k = 0; k < 6; ++k) v.push_back({{std::string("model: ") + name(static_cast<Kind>(k))}, 0.05});
  return v;
}

bool all_valid(const BRep& b, const CurveTypes& t, Rules r) {
  for (std::size_t c = 0; c < t.size(); ++c) {
    auto al = allowed_types(b, static_cast<int>(c));
    if (std::find(al.begin(), al.end(), t[c]) == al.end()) return false;
  }
  return invalid_vertices(b, t, r).empty();
}

// Brute force: is there an assignment of the curves at `vs` making every vertex of vs valid?
// Returns -1 when there are too many curves to try.
int satisfiable_by_brute_force(const BRep& b, const std::vector<int>& vs, Rules r) {
  std::vector<int> cs;
  for (int v : vs)
    for (int c : b.vertices[v].curves) cs.push_back(c);
  std::sort(cs.begin(), cs.end());
  cs.erase(std::unique(cs.begin(), cs.end()), cs.end());
  if (cs.size() > 10) return -1;
  CurveTypes t = initial_types(b);
  std::vector<std::vector<int>> dom;
  for (int c : cs) dom.push_back(allowed_types(b, c));
  std::vector<int> idx(cs.size(), 0);
  for (;;) {
    for (std::size_t k = 0; k < cs.size(); ++k) t[cs[k]] = dom[k][idx[k]];
    bool ok = true;
    for (int v : vs) ok = ok && vertex_type(b, v, t, r) != nullptr;
    if (ok) return 1;
    std::size_t k = 0;
    while (k < cs.size() && ++idx[k] == static_cast<int>(dom[k].size())) idx[k++] = 0;
    if (k == cs.size()) return 0;
  }
}

void check_solvers(const BRep& b, Rules rules) {
  // The greedy searches the paper's domain (allowed_types): compared with the exact solver
  // on the same domain.
  ExactResult ex = solve_exact(b, rules, Objective::changes, false, Domain::table);
  GreedyResult gr = solve_greedy(b, rules);
  RC_TAG(ex.satisfiable ? "satisfiable" : "no valid assignment", gr.ended ? "greedy ended" : "greedy stopped");
  if (gr.ended) RC_ASSERT(all_valid(b, gr.types, rules));  // the greedy's answer is valid
  if (ex.satisfiable) {
    RC_ASSERT(all_valid(b, ex.types, rules));
    RC_ASSERT(ex.cost == count_changes(ex.types, initial_types(b)));
    if (gr.ended) {
      RC_ASSERT(ex.cost <= objective_cost(b, gr.types, Objective::changes));
      ExactResult ea = solve_exact(b, rules, Objective::angles, false, Domain::table);
      RC_ASSERT(ea.satisfiable);
      RC_ASSERT(ea.cost <= objective_cost(b, gr.types, Objective::angles) + 1e-9);
    }
  } else {
    RC_ASSERT(!gr.ended);  // no valid assignment: the greedy cannot have found one
    RC_ASSERT(!ex.conflict.empty());
    // The named vertices conflict, and each one is needed.
    int bf = satisfiable_by_brute_force(b, ex.conflict, rules);
    if (bf >= 0) RC_ASSERT(bf == 0);
    for (std::size_t k = 0; k < ex.conflict.size(); ++k) {
      std::vector<int> rest = ex.conflict;
      rest.erase(rest.begin() + static_cast<long>(k));
      int r = satisfiable_by_brute_force(b, rest, rules);
      if (r >= 0) RC_ASSERT(r == 1);
    }
  }
}

}  // namespace

// (No valid assignment: 10-17 % of the models; 300 cases so that the stated 3 % holds.)
FUNSHEET_PROP(ClassifyProps, ExactIsValidOrNamesAMinimalConflictPaperRules,
              {.min_shares = every_kind() + std::vector<test::MinShare>{{{"satisfiable"}, 0.10},
                                                                        {{"no valid assignment"}, 0.03}},
               .default_cases = 300}) {
  const tmod::Soup s = any_model(6);
  check_solvers(s.brep(), Rules::paper);
}

// Pyramids and bipyramids up to valence 7, in the derived table since it reaches valence 8:
// 300 of 300 models had a valid assignment (valence 6 and 7 were conflicts before, 10-17 %).
// The conflict branch is the paper table's property above.
FUNSHEET_PROP(ClassifyProps, ExactIsValidOrNamesAMinimalConflictDerivedRules,
              {.min_shares = every_kind() + std::vector<test::MinShare>{{{"satisfiable"}, 0.10}},
               .default_cases = 150}) {
  const tmod::Soup s = any_model(7);
  check_solvers(s.brep(), Rules::derived);
}

FUNSHEET_PROP(ClassifyProps, CyclesCoverEveryType2CurveOnceAndCutsLieOnTheirPlanes,
              {.min_shares = {{{"paper rules"}, 0.20}, {{"derived rules"}, 0.20}, {{"with cuts"}, 0.10}}}) {
  const tmod::Soup s = any_model(5);
  BRep b = s.brep();
  const Rules rules = gen_coin() ? Rules::paper : Rules::derived;
  // The buildable optimum, or where there is none (e.g. the notch under the paper's table)
  // the paper's domain's.
  ExactResult ex = solve_exact(b, rules, Objective::changes);
  if (!ex.satisfiable) ex = solve_exact(b, rules, Objective::changes, false, Domain::table);
  RC_PRE(ex.satisfiable);
  RC_TAG(rules == Rules::paper ? "paper rules" : "derived rules");
  Decomposition d = decompose(b, ex.types);
  std::vector<int> seen(b.curves.size(), 0);
  for (const auto& cy : d.cycles)
    for (int c : cy.curves) ++seen[c];
  for (std::size_t c = 0; c < b.curves.size(); ++c) RC_ASSERT(seen[c] == (ex.types[c] == 2 ? 1 : 0));
  RC_TAG(d.cuts.empty() ? "no cuts" : "with cuts");
  // A planar cut lies on its plane; a cut made of triangles with their own normals (a
  // non-planar cycle's spanning surface) has each triangle on its own plane.
  for (const auto& cut : d.cuts) {
    if (!cut.polygon_normals.empty()) RC_TAG("spanning or ruled cut");
    for (size_t i = 0; i < cut.polygons.size(); ++i) {
      const auto& poly = cut.polygons[i];
      const Vec3 n = cut.polygon_normals.empty() ? cut.normal : cut.polygon_normals[i];
      const double offset = cut.polygon_normals.empty() ? cut.offset : dot(n, poly.front());
      for (const Vec3& p : poly) RC_ASSERT(std::abs(dot(n, p) - offset) < 1e-6);
    }
  }
  // Every level 3 sheet refers to usable cuts: one cycle cut, or extension cuts (several
  // when extensions of one glued set meet, as around a pocket); each extension cut is in
  // exactly one level 3 sheet.
  std::vector<int> in_level3(d.cuts.size(), 0);
  for (const auto& f : d.fun_sheets) {
    if (f.level != 3) continue;
    RC_ASSERT(!f.cuts.empty());
    for (int k : f.cuts) {
      RC_ASSERT(d.cuts[k].problem.empty());
      ++in_level3[k];
      if (f.cuts.size() > 1) RC_ASSERT(d.cuts[k].kind == std::string("extension"));
    }
  }
  for (std::size_t k = 0; k < d.cuts.size(); ++k)
    if (d.cuts[k].kind == "extension" && d.cuts[k].problem.empty()) RC_ASSERT(in_level3[k] == 1);
}

FUNSHEET_PROP(ClassifyProps, MutatedModelsAreRefused,
              {.min_shares = every_kind() + std::vector<test::MinShare>{{{"a polygon dropped"}, 0.25},
                                                                        {{"a polygon reversed"}, 0.25}}}) {
  tmod::Soup s = any_model(5);
  const std::size_t k = *rc::gen::resize(rc::kNominalSize, rc::gen::inRange<std::size_t>(0, s.polygons.size()));
  const bool drop = gen_coin();
  RC_TAG(drop ? "a polygon dropped" : "a polygon reversed");
  if (drop)
    s.polygons.erase(s.polygons.begin() + static_cast<long>(k));  // a hole: not closed
  else
    std::reverse(s.polygons[k].begin(), s.polygons[k].end());  // inconsistent orientation
  bool refused = false;
  try {
    s.brep();
  } catch (const Error& e) {
    refused = true;
    RC_ASSERT(std::string(e.what()).find("test model") == 0);  // names the model
  }
  RC_ASSERT(refused);
}

// Issue 12 item 4: the exact solver searches the buildable domain (Type 3 only on concave
// curves). It must remove nothing the generator builds: every valid assignment of the
// paper's domain whose plan has no problem lies in the buildable domain (equivalently, one
// with Type 3 on a convex curve never gives a plan); and where both domains reach the same
// optimum, the buildable optima are exactly the table's optima that lie in the domain.
FUNSHEET_PROP(ClassifyProps, BuildabilityRemovesNoAssignmentTheGeneratorBuilds,
              {.min_shares = every_kind() + std::vector<test::MinShare>{{{"a valid assignment outside the domain"}, 0.10},
                                                                        {{"an assignment with a plan"}, 0.50},
                                                                        {{"optima compared"}, 0.20}}}) {
  const tmod::Soup s = any_model(5);
  BRep b = s.brep();
  const Rules rules = gen_coin() ? Rules::paper : Rules::derived;
  ClassifyOptions o;
  o.rules = rules;
  // The table's optima (what an unconstrained solver proposes) and a few arbitrary valid
  // assignments.
  ExactResult table = solve_exact(b, rules, Objective::changes, true, Domain::table, 16);
  ExactResult any = solve_exact(b, rules, Objective::none, true, Domain::table, 6);
  std::set<CurveTypes> tried(table.solutions.begin(), table.solutions.end());
  tried.insert(any.solutions.begin(), any.solutions.end());
  bool outside = false, planned = false;
  for (const CurveTypes& t : tried) {
    const bool in = in_domain(b, t, Domain::buildable);
    outside = outside || !in;
    const std::string why = plan_problem(classification_of(b, t, o));
    planned = planned || why.empty();
    if (why.empty()) RC_ASSERT(in);
  }
  if (outside) RC_TAG("a valid assignment outside the domain");
  if (planned) RC_TAG("an assignment with a plan");
  ExactResult built = solve_exact(b, rules, Objective::changes, true, Domain::buildable, 16);
  if (built.satisfiable) {
    RC_ASSERT(table.satisfiable);
    RC_ASSERT(built.cost >= table.cost);
    for (const CurveTypes& t : built.solutions) RC_ASSERT(in_domain(b, t, Domain::buildable));
    if (built.cost == table.cost && !table.truncated && !built.truncated) {
      RC_TAG("optima compared");
      std::set<CurveTypes> want;
      for (const CurveTypes& t : table.solutions)
        if (in_domain(b, t, Domain::buildable)) want.insert(t);
      RC_ASSERT(std::set<CurveTypes>(built.solutions.begin(), built.solutions.end()) == want);
    }
  }
}
