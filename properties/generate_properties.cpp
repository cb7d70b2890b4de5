// Acceptance of the generator (issue 5) over the whole corpus and over random members of
// model families: after step 4 the mesh is fundamental (Def. 14) with the expected fun
// sheets per level; the block mesh is valid, still fundamental, positive after smoothing,
// with the expected block count where one is implied; the refined mesh is positive and lies
// on the model.
//
// Expectations come from corpus/*.expect.json (derived by hand, see corpus/README.md) and,
// for the families, by construction (comments at each family).
#include <map>
#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "classify/report.hpp"
#include "dual/sheets.hpp"
#include "generate/generate.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"
#include "model/read_model.hpp"
#include "ops/extract.hpp"
#include "coverage.hpp"
#include "unit/plc_fixtures.hpp"

using namespace funsheet;
namespace fs = std::filesystem;

namespace {

/// The families' and the rigid motions' properties run a default number of cases of their
/// own (each case runs the whole pipeline), RC_PARAMS="max_success=N" overrides it; every
/// case is tagged with the family member it drew and the volume bound, and each stated
/// member must show up (coverage.hpp prints the distribution and the discards).
template <class Property>
void check_property(Property p, int cases, std::vector<test::MinShare> min_shares) {
  test::check_covered(p, {.min_shares = std::move(min_shares), .default_cases = cases});
}

/// Each of `tags` in at least one case in 100 (with 40 cases: in one at least).
std::vector<test::MinShare> each_appears(const std::vector<std::string>& tags) {
  std::vector<test::MinShare> v;
  for (const std::string& t : tags) v.push_back({{t}, 0.01});
  return v;
}
/// The volume bounds draw_max_volume() draws.
const std::vector<std::string> kVolumeTags{"coarsest tets", "max volume bbox/20", "max volume bbox/100",
                                           "max volume bbox/400"};
/// Each family member and volume bound is drawn with odds 1/4 or better: with 40 cases, one
/// of them is missing by chance with probability below 4 x (3/4)^40 = 4e-5.
constexpr int kFamilyCases = 40;

struct Outcome {
  generate::GenerateResult r;
  std::string error;  // generation threw (bad plan, TetGen, ...)
};

Outcome run(const BRep& b, classify::Rules rules, int refine = 2, double max_volume = 0) {
  classify::ClassifyOptions co;
  co.rules = rules;
  generate::GenerateOptions go;
  go.refine = refine;
  go.max_volume = max_volume;
  Outcome o;
  try {
    o.r = generate::generate(b, co, go);
  } catch (const Error& e) {
    o.error = e.what();
  }
  return o;
}

Vec3 extent(const BRep& b) {
  Vec3 lo = b.points[0], hi = b.points[0];
  for (const Vec3& p : b.points) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  return hi - lo;
}

/// A TetGen volume bound for a case (step 5 must not depend on the tet mesh): none (the
/// coarsest mesh), or 1/20, 1/100 or 1/400 of the model's bounding box volume, each drawn
/// with the same odds whatever the case size; tagged.
double draw_max_volume(const BRep& b) {
  static const int fractions[] = {0, 20, 100, 400};
  const int f = fractions[*rc::gen::resize(rc::kNominalSize, rc::gen::inRange(0, 4))];
  RC_TAG(f == 0 ? std::string("coarsest tets") : "max volume bbox/" + std::to_string(f));
  const Vec3 e = extent(b);
  return f == 0 ? 0.0 : e.x * e.y * e.z / f;
}

double diagonal(const BRep& b) {
  Vec3 lo = b.points[0], hi = b.points[0];
  for (const Vec3& p : b.points) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  return norm(hi - lo);
}

std::string first_combinatorial_problem(const HexMesh& m) {
  Topology t = build_topology(m);
  for (const auto& d : validate(m, t, 1))
    if (is_combinatorial(d.problem)) return d.message;
  return "";
}

/// The checks every successful generation must pass (the acceptance list of issue 5).
/// Returns the first failed one, empty when all hold.
std::string acceptance(const BRep& b, const generate::GenerateResult& r) {
  if (!r.failure.empty()) return "stopped: " + r.failure;
  if (!r.is_fundamental) return "not fundamental after step 4";
  std::string bad = first_combinatorial_problem(r.blocks);
  if (!bad.empty()) return "block mesh invalid: " + bad;
  if (!r.blocks_fundamental) return "block mesh not fundamental: " + (r.block_violations.empty() ? "" : r.block_violations[0]);
  if (r.blocks_quality.inverted != 0 || !(r.blocks_quality.min_scaled_jacobian > 0))
    return "block mesh has " + std::to_string(r.blocks_quality.inverted) + " non-positive hexes after smoothing (min " +
           std::to_string(r.blocks_quality.min_scaled_jacobian) + ")";
  if (!(r.refined_quality.min_scaled_jacobian > 0))
    return "refined mesh min scaled Jacobian " + std::to_string(r.refined_quality.min_scaled_jacobian);
  if (!std::isfinite(r.hausdorff) || r.hausdorff > 1e-3 * diagonal(b))
    return "refined boundary off the model: Hausdorff " + std::to_string(r.hausdorff);
  return "";
}

// ---- the corpus ----------------------------------------------------------------------------

/// (model, table) pairs: every corpus model under the paper's table, and under the derived
/// table where its expect.json says something about it.
std::vector<std::string> corpus_cases() {
  std::vector<std::string> v;
  fs::path dir = fs::path(FUNSHEET_SOURCE_DIR) / "corpus";
  if (!fs::exists(dir)) return v;
  for (auto& e : fs::directory_iterator(dir)) {
    fs::path ej = fs::path(e.path()).replace_extension(".expect.json");
    if (e.path().extension() != ".off" || !fs::exists(ej)) continue;
    v.push_back(e.path().stem().string() + "_paper");
    if (nlohmann::json::parse(std::ifstream(ej)).contains("derived_rules")) v.push_back(e.path().stem().string() + "_derived");
  }
  std::sort(v.begin(), v.end());
  return v;
}

class CorpusGenerate : public ::testing::TestWithParam<std::string> {};

TEST_P(CorpusGenerate, FundamentalThenValidPositiveBlocksOnTheModel) {
  const std::string param = GetParam();
  const bool derived = param.ends_with("_derived");
  const std::string name = param.substr(0, param.rfind('_'));
  fs::path dir = fs::path(FUNSHEET_SOURCE_DIR) / "corpus";
  BRep b = read_model((dir / (name + ".off")).string());
  nlohmann::json ex = nlohmann::json::parse(std::ifstream(dir / (name + ".expect.json")));
  // The expectations stated for this table: "expected" (the paper's outcome, under its
  // table) or "derived_rules" (e.g. the extruded L, whose concave-edge ends are outside the
  // paper's table).
  nlohmann::json expected = derived ? ex["derived_rules"] : ex.value("expected", nlohmann::json::object());
  Outcome o = run(b, derived ? classify::Rules::derived : classify::Rules::paper);
  // Known generator failures, listed in docs/generator.md: expected to fail until
  // fixed; the test fails as soon as one of them passes, so the list cannot go stale.
  // (none at present: nonsweepable under the paper's table went through once the bisecting
  // cuts were turned off the other groove's curves)
  static const std::map<std::string, std::string> known_failures = {};
  // Models that the classification (paper Sect. 3.1-3.3: its table and greedy) cannot
  // classify, so not generator cases: listed with the reason and the failure expected, and
  // skipped only while they fail that way. Any other classification failure fails the test,
  // and so does a listed model that classifies or fails otherwise (update the list).
  struct KnownClassificationFailure {
    const char* reason;
    const char* error;  // what the classification's error says
  };
  static const std::map<std::string, KnownClassificationFailure> known_classification_failures = {
      {"house_corner_paper",
       {"the paper's greedy (Sect. 3.3) loops at point 5; every valid assignment of the paper's table has "
        "Type 3 on a convex 90 degree curve, which cannot be built (docs/generator.md)",
        "classification failed: greedy loops: the assignment repeats when fixing vertex at point 5"}},
      {"notch_paper",
       {"the paper's greedy (Sect. 3.3) is order-dependent and loops at point 0 (the derived table "
        "classifies it: notch_derived)",
        "classification failed: greedy loops: the assignment repeats when fixing vertex at point 0"}},
      {"pentagonal_pyramid_paper",
       {"its apex has valence 5, outside the paper's vertex table: no valid assignment",
        "classification failed: vertex at point 0 (valence 5) matches no vertex type whatever its curves' types"}},
  };
  auto known = known_failures.find(param);
  auto known_class = known_classification_failures.find(param);
  if (known_class != known_classification_failures.end()) {
    if (o.error.find(known_class->second.error) != std::string::npos)
      GTEST_SKIP() << param << ": known classification failure (" << known_class->second.reason << "): " << o.error;
    FAIL() << param << " is listed as a known classification failure (" << known_class->second.reason
           << ") but does not fail that way any more: update the list" << (o.error.empty() ? "" : "; error: " + o.error);
  }
  if (!o.error.empty()) {
    if (known != known_failures.end())
      GTEST_SKIP() << param << ": known generator failure (" << known->second << "): " << o.error;
    FAIL() << param << ": " << o.error;
  }
  if (known != known_failures.end()) {
    if (!o.r.failure.empty())
      GTEST_SKIP() << param << ": known generator failure (" << known->second << "): " << o.r.failure;
    ADD_FAILURE() << param << " is listed as a known generator failure but now runs: remove it from the list";
  }
  const generate::GenerateResult& r = o.r;
  if (expected.contains("fun_sheets")) {
    EXPECT_EQ(r.inserted[0], expected["fun_sheets"]["level1"].get<int>()) << param;
    EXPECT_EQ(r.inserted[1], expected["fun_sheets"]["level2"].get<int>()) << param;
    EXPECT_EQ(r.inserted[2], expected["fun_sheets"]["level3"].get<int>()) << param;
  }
  for (const std::string& v : r.violations) ADD_FAILURE() << param << ": " << v;
  EXPECT_EQ(acceptance(b, r), "") << param;
  if (expected.contains("blocks") && r.failure.empty()) {
    EXPECT_EQ(r.blocks.num_hexes(), expected["blocks"].get<int>()) << param;
  }
  for (const auto& k : r.kept)
    std::cout << "[ kept     ] " << param << ": sheet " << k.sheet << " (" << k.hexes << " hexes): " << k.reason << "\n";
  std::cout << "[ outcome  ] " << param << ": " << r.blocks.num_hexes() << " blocks, refined min SJ "
            << r.refined_quality.min_scaled_jacobian << ", Hausdorff " << r.hausdorff << "\n";
}

INSTANTIATE_TEST_SUITE_P(Corpus, CorpusGenerate, ::testing::ValuesIn(corpus_cases()),
                         [](const auto& info) { return info.param; });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CorpusGenerate);

// ---- model families --------------------------------------------------------------------------

/// A number in [lo, hi) thousandths, uniform whatever the case size (rc::gen::inRange alone
/// scales its range with the case size: the first case would always get lo).
double draw(int lo_milli, int hi_milli) {
  return *rc::gen::resize(rc::kNominalSize, rc::gen::inRange(lo_milli, hi_milli)) / 1000.0;
}
/// An integer in [lo, hi), uniform whatever the case size.
int draw_int(int lo, int hi) { return *rc::gen::resize(rc::kNominalSize, rc::gen::inRange(lo, hi)); }

/// A right prism over the convex polygon with corners p (counter-clockwise seen from +z),
/// between z = 0 and z = h.
BRep prism(const std::vector<std::array<double, 2>>& p, double h, const std::string& name) {
  const Index n = static_cast<Index>(p.size());
  std::vector<Vec3> pts;
  for (auto& q : p) pts.push_back({q[0], q[1], 0});
  for (auto& q : p) pts.push_back({q[0], q[1], h});
  std::vector<std::vector<Index>> polys;
  std::vector<Index> bottom, top;
  for (Index i = n - 1; i >= 0; --i) bottom.push_back(i);
  for (Index i = 0; i < n; ++i) top.push_back(n + i);
  polys.push_back(bottom);
  polys.push_back(top);
  for (Index i = 0; i < n; ++i) polys.push_back({i, (i + 1) % n, n + (i + 1) % n, n + i});
  return build_brep(pts, polys, name);
}

/// A box [0,dim] with some corners cut off, each by the plane through the three points at
/// the given fractions of its three edges (depth[c][axis]; corner c's bit i says it is at
/// the upper end of axis i).
BRep box_with_cut_corners(const std::array<double, 3>& dim, const std::map<int, std::array<double, 3>>& depth) {
  auto corner = [&](int c) { return Vec3{c & 1 ? dim[0] : 0, c & 2 ? dim[1] : 0, c & 4 ? dim[2] : 0}; };
  std::vector<Vec3> P;
  std::map<std::pair<int, int>, Index> id;  // (corner, -1) or (corner, axis of the edge it is cut on)
  auto point = [&](int c, int axis) {
    auto [it, fresh] = id.emplace(std::pair{c, axis}, static_cast<Index>(P.size()));
    if (fresh) {
      Vec3 p = corner(c);
      if (axis >= 0) {
        const double d = depth.at(c)[axis] * dim[axis];
        (axis == 0 ? p.x : axis == 1 ? p.y : p.z) += (c >> axis & 1) ? -d : d;
      }
      P.push_back(p);
    }
    return it->second;
  };
  // the box's faces (outward, as in the cube fixture), corners by their bits
  const std::vector<std::vector<int>> box_faces{{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                                {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  std::vector<std::vector<Index>> F;
  for (const auto& f : box_faces) {
    std::vector<Index> poly;
    for (int i = 0; i < 4; ++i) {
      const int c = f[i], prev = f[(i + 3) % 4], next = f[(i + 1) % 4];
      if (!depth.count(c)) {
        poly.push_back(point(c, -1));
        continue;
      }
      auto axis_to = [&](int o) { return (c ^ o) == 1 ? 0 : (c ^ o) == 2 ? 1 : 2; };
      poly.push_back(point(c, axis_to(prev)));
      poly.push_back(point(c, axis_to(next)));
    }
    F.push_back(poly);
  }
  const Vec3 centre{dim[0] / 2, dim[1] / 2, dim[2] / 2};
  for (const auto& [c, d] : depth) {
    std::vector<Index> tri{point(c, 0), point(c, 1), point(c, 2)};
    const Vec3 n = cross(P[tri[1]] - P[tri[0]], P[tri[2]] - P[tri[0]]);
    if (dot(n, corner(c) - centre) < 0) std::swap(tri[1], tri[2]);
    F.push_back(tri);
  }
  return build_brep(P, F, "box with cut corners");
}

}  // namespace

TEST(GenerateFamilies, RandomBoxesGiveEightBlocks) {
  // A box is the cube's case (Fig. 10): 6 level 1 sheets, one hex per corner, 2 x 2 x 2.
  check_property([] {
    double a = draw(300, 3000), b = draw(300, 3000), c = draw(300, 3000);
    BRep box = prism({{{0, 0}}, {{a, 0}}, {{a, b}}, {{0, b}}}, c, "random box");
    Outcome o = run(box, classify::Rules::paper, 2, draw_max_volume(box));
    RC_ASSERT(o.error == "");
    RC_ASSERT(acceptance(box, o.r) == "");
    RC_ASSERT(o.r.inserted == (std::array<int, 3>{6, 0, 0}));
    RC_ASSERT(o.r.blocks.num_hexes() == 8);
  }, kFamilyCases, each_appears(kVolumeTags));
}

TEST(GenerateFamilies, RandomConvexPrismsGiveOneBlockPerVertex) {
  // A prism over a convex n-gon: convex, every vertex 3-valent with all curves Type 1
  // (V3A), so one level 1 sheet per surface (n + 2) and each vertex captured by one hex
  // (Sect. 3.1): the n-gon split into n quads around its centre, times 2 layers = 2n
  // blocks, one per vertex.
  check_property([] {
    const int n = draw_int(3, 7);
    RC_TAG(std::to_string(n) + "-gon");
    std::vector<double> ang;
    for (int i = 0; i < n; ++i) ang.push_back(2 * std::numbers::pi * (i + draw(-250, 250)) / n);
    std::vector<std::array<double, 2>> p;
    double r = draw(500, 2000);
    for (double t : ang) p.push_back({r * std::cos(t), r * std::sin(t)});
    BRep b = prism(p, draw(300, 2000), "random prism");
    Outcome o = run(b, classify::Rules::paper, 2, draw_max_volume(b));
    RC_ASSERT(o.error == "");
    RC_ASSERT(acceptance(b, o.r) == "");
    RC_ASSERT(o.r.inserted == (std::array<int, 3>{n + 2, 0, 0}));
    RC_ASSERT(o.r.blocks.num_hexes() == 2 * n);
  }, kFamilyCases, each_appears({"3-gon", "4-gon", "5-gon", "6-gon"}) + each_appears(kVolumeTags));
}

TEST(GenerateFamilies, RandomExtrudedLGivesTwentyFourBlocks) {
  // The extruded L (corpus/README.md) with random arm sizes: under the derived table its initial
  // types are valid (concave curve Type 3, its ends (3,1,1)): 6 level 1 sheets (the
  // surfaces away from the concave curve), 2 level 2 (the two surfaces at it, continued
  // into the volume) and 2 level 3 (the other sides of the two extension cuts); each of
  // the 3 boxes the cuts make is 2 x 2 x 2: 24 blocks.
  check_property([] {
    double a = draw(1200, 3000), b = draw(1200, 3000), ax = draw(400, 1000) * a, by = draw(400, 1000) * b;
    ax = std::min(ax, a - 0.3);
    by = std::min(by, b - 0.3);
    // L in the xy plane: [0,a] x [0,by] union [0,ax] x [0,b], counter-clockwise.
    BRep L = prism({{{0, 0}}, {{a, 0}}, {{a, by}}, {{ax, by}}, {{ax, b}}, {{0, b}}}, draw(300, 2000), "random L");
    Outcome o = run(L, classify::Rules::derived, 2, draw_max_volume(L));
    RC_ASSERT(o.error == "");
    RC_ASSERT(acceptance(L, o.r) == "");
    RC_ASSERT(o.r.inserted == (std::array<int, 3>{6, 2, 2}));
    RC_ASSERT(o.r.blocks.num_hexes() == 24);
  }, kFamilyCases, each_appears(kVolumeTags));
}

TEST(GenerateFamilies, RandomExtrudedStaircasesGiveEightBlocksPerCell) {
  // A staircase of k steps (k = 2 is the L), extruded: 0 = X_0 < X_1 < ... < X_k and
  // H_1 > ... > H_k, step i spans [X_{i-1}, X_i] x [0, H_i]. Its k - 1 concave corners
  // (X_i, H_{i+1}) give vertical concave curves; under the derived table each is Type 3
  // with (3,1,1) ends, as for the L. The two surfaces at each (the step top y = H_{i+1}
  // and the riser x = X_i) are continued into the volume to the far boundary (level 2,
  // 2(k - 1) of them), the other sides of those cuts are level 3, and the 6 remaining
  // surfaces are level 1. The cuts cross, splitting the staircase into a grid of cells,
  // column j holding k - j + 1 of them: k(k + 1)/2 boxes, each with one fun sheet along each
  // of its 6 sides, so 2 x 2 x 2 hexes each (as the cube): 4k(k + 1) blocks.
  check_property([] {
    const int k = draw_int(2, 6);  // 2..5 steps
    RC_TAG(std::to_string(k) + " steps");
    std::vector<double> X{0}, H(k + 2, 0);
    for (int i = 1; i <= k; ++i) X.push_back(X.back() + draw(500, 1500));
    H[k] = draw(300, 1000);
    for (int i = k - 1; i >= 1; --i) H[i] = H[i + 1] + draw(300, 1000);
    // Counter-clockwise: along the bottom, up the last step, then down the staircase.
    std::vector<std::array<double, 2>> p{{{0, 0}}, {{X[k], 0}}, {{X[k], H[k]}}};
    for (int i = k - 1; i >= 1; --i) {
      p.push_back({{X[i], H[i + 1]}});
      p.push_back({{X[i], H[i]}});
    }
    p.push_back({{0, H[1]}});
    BRep b = prism(p, draw(300, 2000), "random staircase");
    Outcome o = run(b, classify::Rules::derived, 2, draw_max_volume(b));
    RC_ASSERT(o.error == "");
    RC_ASSERT(acceptance(b, o.r) == "");
    RC_ASSERT(o.r.inserted == (std::array<int, 3>{6, 2 * (k - 1), 2 * (k - 1)}));
    RC_ASSERT(o.r.blocks.num_hexes() == 4 * k * (k + 1));
  }, kFamilyCases, each_appears({"2 steps", "3 steps", "4 steps", "5 steps"}) + each_appears(kVolumeTags));
}

TEST(GenerateFamilies, RandomTruncatedBoxesGiveOneBlockPerVertex) {
  // A box with one corner cut off by a plane through its three edges at random distances:
  // convex, 7 surfaces, 10 vertices, all 3-valent and V3A (all curves convex, Type 1), so
  // one level 1 sheet per surface and one hex per vertex: 10 blocks.
  check_property([] {
    double a = draw(800, 2000), b = draw(800, 2000), c = draw(800, 2000);
    double u = draw(200, 600) * a, v = draw(200, 600) * b, w = draw(200, 600) * c;
    // corner (a,b,c) cut: points (a-u,b,c), (a,b-v,c), (a,b,c-w).
    std::vector<Vec3> P{{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0}, {0, 0, c}, {a, 0, c}, {a - u, b, c}, {0, b, c},
                        {a, b - v, c}, {a, b, c - w}};
    std::vector<std::vector<Index>> F{{0, 3, 2, 1},       {0, 1, 5, 4},    {0, 4, 7, 3}, {1, 2, 9, 8, 5},
                                      {3, 7, 6, 9, 2},    {4, 5, 8, 6, 7}, {6, 8, 9}};
    BRep tb = build_brep(P, F, "truncated box");
    RC_ASSERT(tb.vertices.size() == 10u);
    Outcome o = run(tb, classify::Rules::paper, 2, draw_max_volume(tb));
    RC_ASSERT(o.error == "");
    RC_ASSERT(acceptance(tb, o.r) == "");
    RC_ASSERT(o.r.inserted == (std::array<int, 3>{7, 0, 0}));
    RC_ASSERT(o.r.blocks.num_hexes() == 10);
  }, kFamilyCases, each_appears(kVolumeTags));
}

TEST(GenerateFamilies, RandomCornerTruncationsGiveOneBlockPerVertex) {
  // Random simple convex polyhedra: a box with a random set of its corners (1 to 4) each cut
  // off by a plane through its three edges at random depths (below half the edge, so the
  // cuts do not meet). Every vertex is 3-valent with convex curves only (all Type 1, V3A):
  // one level 1 sheet per surface (6 + k) and one hex per vertex (8 + 2k: each cut corner
  // becomes three vertices), as for the cube and the truncated box.
  check_property([] {
    const std::array<double, 3> dim{draw(800, 2000), draw(800, 2000), draw(800, 2000)};
    std::vector<int> order{0, 1, 2, 3, 4, 5, 6, 7};
    const int k = draw_int(1, 5);
    RC_TAG(std::to_string(k) + " cut corners");
    std::map<int, std::array<double, 3>> depth;  // per cut corner, per axis (fraction of the edge)
    for (int i = 0; i < k; ++i) {
      const int j = draw_int(i, 8);
      std::swap(order[i], order[j]);
      depth[order[i]] = {};
    }
    for (auto& [c, d] : depth) d = {draw(200, 450), draw(200, 450), draw(200, 450)};
    BRep b = box_with_cut_corners(dim, depth);
    RC_ASSERT(b.vertices.size() == static_cast<size_t>(8 + 2 * k));
    Outcome o = run(b, classify::Rules::paper, 2, draw_max_volume(b));
    RC_ASSERT(o.error == "");
    RC_ASSERT(acceptance(b, o.r) == "");
    RC_ASSERT(o.r.inserted == (std::array<int, 3>{6 + k, 0, 0}));
    RC_ASSERT(o.r.blocks.num_hexes() == 8 + 2 * k);
  }, kFamilyCases,
     each_appears({"1 cut corners", "2 cut corners", "3 cut corners", "4 cut corners"}) + each_appears(kVolumeTags));
}

TEST(GenerateExtraction, AnOrderThatGetsStuckIsOneValidContraction) {
  // The case CI's rapidcheck run found (seed 3674954513181982766): a 1204 x 810 x 1340 box
  // with corners 0, 1, 2 cut. On its 16-tet mesh single extractions in sheet-id order stop
  // with secondary sheets left (self-touching ones, doublets); contracting the whole
  // secondary set at once gives the 14 blocks in one round.
  const std::map<int, std::array<double, 3>> depth{
      {0, {0.200, 0.200, 0.212}}, {1, {0.316, 0.200, 0.200}}, {2, {0.207, 0.200, 0.200}}};
  BRep b = box_with_cut_corners({1204, 810, 1340}, depth);
  Outcome o = run(b, classify::Rules::paper);
  ASSERT_EQ(o.error, "");
  EXPECT_EQ(o.r.rounds.size(), 1u);
  EXPECT_TRUE(o.r.kept.empty());
  EXPECT_EQ(o.r.blocks.num_hexes(), 8 + 2 * 3);
  EXPECT_EQ(acceptance(b, o.r), "");
  EXPECT_EQ(generate::result_status(o.r), "ok");
  // The sequence on the same fundamental mesh (the sequential step 5 this replaced): passes
  // over the secondary sheets in id order, each sheet followed through the extractions by one
  // of its (hex, edge group), each extraction kept when the mesh stays fundamental.
  HexMesh m = o.r.fundamental;
  FaceLabels labels = o.r.fundamental_labels;
  Index left = 0;
  for (bool progress = true; progress;) {
    progress = false;
    Topology t = build_topology(m);
    Sheets sh = primal_sheets(m, t);
    const generate::FundamentalSummary fs = generate::summarize_fundamental(m, labels);
    std::vector<std::pair<Index, int>> where;  // per secondary sheet, a hex and its group
    for (Index s = 0; s < sh.count(); ++s)
      if (!fs.fun[s]) {
        const Index h = sh.sheet_hexes[s][0];
        where.push_back({h, sh.hex_sheet[h][0] == s ? 0 : (sh.hex_sheet[h][1] == s ? 1 : 2)});
      }
    left = static_cast<Index>(where.size());
    for (auto& [h, g] : where) {
      if (h == kNone) continue;
      HexMesh m2 = m;
      FaceLabels l2 = labels;
      ExtractResult r = extract_sheet(m2, l2, t, sh, sh.hex_sheet[h][g]);
      if (!r.ok() || !generate::summarize_fundamental(m2, l2).fundamental) continue;
      m = std::move(m2);
      labels = std::move(l2);
      progress = true;
      --left;
      for (auto& w : where)
        if (w.first != kNone) w.first = r.hex_map[w.first];
      t = build_topology(m);
      sh = primal_sheets(m, t);
    }
  }
  EXPECT_GT(left, 0) << "single extractions in sheet-id order no longer get stuck here: this example tests nothing";
}

TEST(GenerateFamilies, RigidMotionsAndTetDensitiesKeepTheDecomposition) {
  // The block mesh depends on the model only (step 5 contracts the whole secondary set, so
  // no order and no tet mesh enters it): under a random rigid motion (half of the cases)
  // and a random TetGen volume bound, the same fun sheets, blocks, block nodes and Def. 14.
  // Rotated and translated in doubles, a slanted face is planar only up to rounding; the
  // generator computes on the model made exactly planar (model/exact_planar.hpp), and where
  // two cut polygons cross, the PLC triangulates both along one crossing segment
  // (generate/plc.cpp); a cut's section is judged on its shape, whatever corners rounding
  // gave it (classify/cycles.cpp, test Cuts.NonsweepableCutsDoNotDependOnARigidMotion).
  const fs::path dir = fs::path(FUNSHEET_SOURCE_DIR) / "corpus";
  if (!fs::exists(dir)) GTEST_SKIP() << "no corpus";
  struct M {
    const char* name;
    classify::Rules rules;
  };
  static const M models[] = {{"cube", classify::Rules::paper},       {"pyramid", classify::Rules::paper},
                             {"bipyramid", classify::Rules::paper},  {"extruded_l", classify::Rules::paper},
                             {"notch", classify::Rules::derived},   {"house", classify::Rules::paper},
                             {"octahedron", classify::Rules::paper}, {"nonsweepable", classify::Rules::derived},
                             {"nonsweepable", classify::Rules::paper},  {"house_corner", classify::Rules::derived}};
  struct Original {
    std::array<int, 3> inserted;
    Index blocks, nodes;
  };
  std::map<const M*, Original> original;
  for (const M& m : models) {
    BRep b = read_model((dir / (std::string(m.name) + ".off")).string());
    Outcome o = run(b, m.rules, 1);
    ASSERT_EQ(o.error, "") << m.name;
    ASSERT_EQ(generate::result_status(o.r), "ok") << m.name;
    original[&m] = {o.r.inserted, o.r.blocks.num_hexes(), o.r.blocks.num_nodes()};
  }
  // Every model (and table), moved and not, and every volume bound shows up: with 100 cases
  // a model (odds 1/10) is missing by chance with probability below 10 x (9/10)^100 = 3e-4.
  constexpr int kRigidCases = 100;
  auto model_tag = [](const M& m) {
    return std::string(m.name) + (m.rules == classify::Rules::paper ? " (paper)" : " (derived)");
  };
  std::vector<std::string> rigid_tags(kVolumeTags);
  for (const M& m : models) rigid_tags.push_back(model_tag(m));
  rigid_tags.push_back("moved");
  rigid_tags.push_back("not moved");
  check_property([&] {
    const M& m = models[draw_int(0, static_cast<int>(std::size(models)))];
    BRep b = read_model((dir / (std::string(m.name) + ".off")).string());
    RC_TAG(model_tag(m));
    const bool moved = draw_int(0, 2) == 1;
    RC_TAG(moved ? "moved" : "not moved");
    if (moved) {
      // A uniformly random rotation (unit quaternion from three uniforms) and a translation.
      const double u1 = draw(0, 1000), u2 = draw(0, 1000), u3 = draw(0, 1000);
      const double x = std::sqrt(1 - u1) * std::sin(2 * std::numbers::pi * u2),
                   y = std::sqrt(1 - u1) * std::cos(2 * std::numbers::pi * u2),
                   z = std::sqrt(u1) * std::sin(2 * std::numbers::pi * u3),
                   w = std::sqrt(u1) * std::cos(2 * std::numbers::pi * u3);
      const funsheet::testing::RigidMotion move{x, y, z, w, {draw(-5000, 5000), draw(-5000, 5000), draw(-5000, 5000)}};
      std::vector<Vec3> P;
      for (const Vec3& p : b.points) P.push_back(move(p));
      b = build_brep(P, b.polygons, std::string(m.name) + " moved");
    }
    Outcome o = run(b, m.rules, 1, draw_max_volume(b));
    RC_ASSERT(o.error == "");
    RC_ASSERT(acceptance(b, o.r) == "");
    RC_ASSERT(o.r.inserted == original[&m].inserted);
    RC_ASSERT(o.r.blocks.num_hexes() == original[&m].blocks);
    RC_ASSERT(o.r.blocks.num_nodes() == original[&m].nodes);
  }, kRigidCases, each_appears(rigid_tags));
}
