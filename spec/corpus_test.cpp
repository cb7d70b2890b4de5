// The corpus (corpus/*.off) classified (paper Sect. 3.1, 3.3) against the outcomes derived
// by hand in corpus/README.md and recorded in corpus/*.expect.json: initially invalid
// vertices, whether a valid assignment exists, the fewest changes and the number of optimal
// assignments (exact solver), and where the paper or corpus/README.md state them, the greedy's order,
// final types, cycles, cuts and fun sheets per level.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "classify/classify.hpp"
#include "classify/cycles.hpp"
#include "model/read_model.hpp"
#include "support/corpus.hpp"

namespace fs = std::filesystem;
using namespace funsheet;
using namespace funsheet::classify;
using nlohmann::json;

namespace {

using funsheet::testing::corpus_models;
using funsheet::testing::kCorpus;

struct Loaded {
  BRep brep;
  json expect;
};

Loaded load(const std::string& name) {
  std::ifstream in(kCorpus / (name + ".expect.json"));
  return {read_model((kCorpus / (name + ".off")).string()), json::parse(in)};
}

std::set<int> points_of(const BRep& b, const std::vector<int>& vertices) {
  std::set<int> s;
  for (int v : vertices) s.insert(b.vertices[v].point);
  return s;
}

int curve_of(const BRep& b, const json& ends) {
  int c = b.curve_between(ends[0].get<int>(), ends[1].get<int>());
  EXPECT_GE(c, 0) << "no curve " << ends;
  return c;
}

std::map<int, int> levels(const Decomposition& d) {
  std::map<int, int> n{{1, 0}, {2, 0}, {3, 0}};
  for (const auto& s : d.fun_sheets) ++n[s.level];
  return n;
}

class CorpusClassify : public ::testing::TestWithParam<std::string> {};

TEST_P(CorpusClassify, PaperRulesAsDerivedByHand) {
  auto [b, x] = load(GetParam());
  const json& r = x["paper_rules"];
  CurveTypes init = initial_types(b);
  std::set<int> want;
  for (auto& i : r["initial_invalid"]) want.insert(i.get<int>());
  EXPECT_EQ(points_of(b, invalid_vertices(b, init, Rules::paper)), want);
  // min_changes and optimal_assignments are derived over the paper's domain (Type 2 or 3 on
  // any curve); paper_rules.buildable over the buildable one (Type 3 only on concave curves).
  ExactResult e = solve_exact(b, Rules::paper, Objective::changes, r.contains("optimal_assignments"), Domain::table);
  EXPECT_EQ(e.satisfiable, r["valid_assignment_exists"].get<bool>());
  if (!e.satisfiable) {
    EXPECT_FALSE(e.conflict.empty());
    return;
  }
  EXPECT_TRUE(invalid_vertices(b, e.types, Rules::paper).empty());
  if (r.contains("min_changes")) {
    EXPECT_EQ(e.cost, r["min_changes"].get<double>());
    EXPECT_EQ(count_changes(e.types, init), r["min_changes"].get<int>());
  }
  if (r.contains("optimal_assignments")) {
    EXPECT_FALSE(e.truncated);
    EXPECT_EQ(e.solutions.size(), r["optimal_assignments"].get<std::size_t>());
  }
}

TEST_P(CorpusClassify, PaperRulesBuildableAssignments) {
  auto [b, x] = load(GetParam());
  if (!x["paper_rules"].contains("buildable")) GTEST_SKIP() << "corpus/README.md derives no buildable count";
  const json& r = x["paper_rules"]["buildable"];
  ExactResult e = solve_exact(b, Rules::paper, Objective::changes, true);  // Domain::buildable
  EXPECT_EQ(e.satisfiable, r["assignment_exists"].get<bool>());
  if (!e.satisfiable) {
    // The minimal conflict is the set derived in corpus/README.md, or one of them.
    std::set<int> got = points_of(b, e.conflict);
    bool match = false;
    for (const auto& c : r["conflicts"]) match = match || got == c.get<std::set<int>>();
    EXPECT_TRUE(match) << "conflict of " << got.size() << " vertices not among the derived ones";
    return;
  }
  EXPECT_TRUE(in_domain(b, e.types, Domain::buildable));
  EXPECT_EQ(e.cost, r["min_changes"].get<double>());
  EXPECT_FALSE(e.truncated);
  EXPECT_EQ(e.solutions.size(), r["optimal_assignments"].get<std::size_t>());
}

TEST_P(CorpusClassify, DerivedRulesWhereDesignImpliesThem) {
  auto [b, x] = load(GetParam());
  if (!x.contains("derived_rules")) GTEST_SKIP() << "corpus/README.md makes no claim under the derived table";
  const json& d = x["derived_rules"];
  CurveTypes init = initial_types(b);
  EXPECT_EQ(invalid_vertices(b, init, Rules::derived).empty(), d["initial_valid"].get<bool>());
  if (d.contains("fun_sheets")) {
    auto n = levels(decompose(b, init));
    EXPECT_EQ(n[1], d["fun_sheets"]["level1"].get<int>());
    EXPECT_EQ(n[2], d["fun_sheets"]["level2"].get<int>());
    EXPECT_EQ(n[3], d["fun_sheets"]["level3"].get<int>());
  }
}

INSTANTIATE_TEST_SUITE_P(Model, CorpusClassify, ::testing::ValuesIn(corpus_models()),
                         [](const auto& info) { return info.param; });

// Fig. 15/16: the greedy's order a, b, d, c, a, e, its final types, vertex types, the two
// cycles closed on the bottom, 2 cuts, 3 level 1 and 4 level 3 fun sheets.
TEST(CorpusHouse, GreedyOutcomeOfFig15) {
  auto [b, x] = load("house");
  const json& e = x["expected"];
  GreedyResult g = solve_greedy(b, Rules::paper);
  ASSERT_TRUE(g.ended) << g.failure;
  std::vector<int> order;
  for (const auto& s : g.trace) order.push_back(b.vertices[s.vertex].point);
  EXPECT_EQ(order, e["greedy_order"].get<std::vector<int>>());
  std::set<int> type2;
  for (auto& c : e["type2_curves"]) type2.insert(curve_of(b, c));
  for (std::size_t c = 0; c < b.curves.size(); ++c)
    EXPECT_EQ(g.types[c], type2.count(static_cast<int>(c)) ? 2 : 1) << curve_name(b, static_cast<int>(c));
  for (auto& [idx, name] : e["vertex_types"].items()) {
    const VertexType* t = vertex_type(b, b.vertex_at(std::stoi(idx)), g.types, Rules::paper);
    ASSERT_NE(t, nullptr) << "vertex " << idx;
    EXPECT_EQ(t->name, name.get<std::string>()) << "vertex " << idx;
  }
  Decomposition d = decompose(b, g.types);
  std::set<std::set<int>> cycles, want;
  for (const auto& c : d.cycles) cycles.insert(points_of(b, c.vertices));
  for (auto& c : e["cycles"]) want.insert(std::set<int>(c.begin(), c.end()));
  EXPECT_EQ(cycles, want);
  std::set<std::set<int>> closing, want_closing;
  for (const auto& v : d.virtual_curves) {
    EXPECT_EQ(v.kind, "surface");
    closing.insert({b.vertices[v.vertices[0]].point, b.vertices[v.vertices[1]].point});
  }
  for (auto& v : e["virtual_curves"]) want_closing.insert({v[0].get<int>(), v[1].get<int>()});
  EXPECT_EQ(closing, want_closing);
  EXPECT_EQ(static_cast<int>(d.cuts.size()), e["cuts"].get<int>());
  auto n = levels(d);
  EXPECT_EQ(n[1], e["fun_sheets"]["level1"].get<int>());
  EXPECT_EQ(n[2], e["fun_sheets"]["level2"].get<int>());
  EXPECT_EQ(n[3], e["fun_sheets"]["level3"].get<int>());
}

// Fig. 10: nothing to change; one level 1 sheet per surface.
TEST(CorpusCube, OneLevel1SheetPerSurface) {
  auto [b, x] = load("cube");
  const json& e = x["expected"];
  GreedyResult g = solve_greedy(b, Rules::paper);
  ASSERT_TRUE(g.ended);
  EXPECT_TRUE(g.trace.empty());
  for (auto& [idx, name] : e["vertex_types"].items())
    EXPECT_EQ(vertex_type(b, b.vertex_at(std::stoi(idx)), g.types, Rules::paper)->name, name.get<std::string>());
  Decomposition d = decompose(b, g.types);
  EXPECT_EQ(static_cast<int>(d.cuts.size()), e["cuts"].get<int>());
  EXPECT_EQ(levels(d)[1], e["fun_sheets"]["level1"].get<int>());
}

// Fig. 12: one opposite pair of the apex's curves becomes Type 2; the apex is V4A, the two
// base corners on that pair V3B; one cycle closed on the base, one cut, 3 + 2 fun sheets.
TEST(CorpusPyramid, Fig12Propagation) {
  auto [b, x] = load("pyramid");
  const json& e = x["expected"];
  GreedyResult g = solve_greedy(b, Rules::paper);
  ASSERT_TRUE(g.ended);
  std::set<int> type2;
  for (std::size_t c = 0; c < b.curves.size(); ++c)
    if (g.types[c] == 2) type2.insert(static_cast<int>(c));
  bool one_of = false;
  for (auto& pair : e["type2_curves_one_of"])
    one_of |= type2 == std::set<int>{curve_of(b, pair[0]), curve_of(b, pair[1])};
  EXPECT_TRUE(one_of);
  EXPECT_EQ(vertex_type(b, b.vertex_at(0), g.types, Rules::paper)->name, e["apex_type"].get<std::string>());
  int v3b = 0;
  for (int p = 1; p <= 4; ++p) v3b += vertex_type(b, b.vertex_at(p), g.types, Rules::paper)->name == "V3B";
  EXPECT_EQ(v3b, 2);
  Decomposition d = decompose(b, g.types);
  EXPECT_EQ(static_cast<int>(d.cycles.size()), e["cycles"].get<int>());
  EXPECT_EQ(static_cast<int>(d.virtual_curves.size()), e["virtual_curves"].get<int>());
  EXPECT_EQ(static_cast<int>(d.cuts.size()), e["cuts"].get<int>());
  auto n = levels(d);
  EXPECT_EQ(n[1], e["fun_sheets"]["level1"].get<int>());
  EXPECT_EQ(n[3], e["fun_sheets"]["level3"].get<int>());
}

}  // namespace
