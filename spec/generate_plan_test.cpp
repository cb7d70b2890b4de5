// Steps 2-5 of the generator on hand-made plans (paper Sect. 3, Fig. 10 and Fig. 15-16):
// the fun sheets are given, as the classification would give them.
#include <gtest/gtest.h>

#include <cmath>

#include "classify/report.hpp"
#include "generate/generate.hpp"
#include "model/read_model.hpp"
#include "classify_models.hpp"
#include "unit/plc_fixtures.hpp"

using namespace funsheet;
using namespace funsheet::generate;

namespace {

FunSheetSpec level1(std::vector<int> surfaces, std::string name) {
  FunSheetSpec s;
  s.level = 1;
  s.surfaces = std::move(surfaces);
  s.name = std::move(name);
  return s;
}

FunSheetSpec level3(int cut, int side, std::string name) {
  FunSheetSpec s;
  s.level = 3;
  s.cuts = {{cut, side}};
  s.name = std::move(name);
  return s;
}

}  // namespace

TEST(GeneratePlan, CubeGivesEightBlocks) {
  // Fig. 10: a convex 3-valent model, one level 1 fun sheet per surface; each corner is
  // captured by one hex, the intersection of three level 1 sheets: 2 x 2 x 2 = 8 blocks.
  BRep cube = funsheet::testing::box_brep();
  Plan plan;
  for (int s = 0; s < 6; ++s) plan.sheets.push_back(level1({s}, "surface " + std::to_string(s)));
  GenerateOptions opt;
  opt.refine = 2;
  GenerateResult r = generate_from_plan(cube, plan, opt);
  EXPECT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_TRUE(r.is_fundamental);
  EXPECT_EQ(r.fun_levels[0], 6);
  EXPECT_EQ(r.blocks.num_hexes(), 8);
  EXPECT_TRUE(r.blocks_fundamental);
  EXPECT_TRUE(r.kept.empty());
}

TEST(GeneratePlan, HouseGivesTwentyFourBlocks) {
  // Fig. 15-16: level 1 sheets roof (surfaces 0-3, joined by the Type 2 curves [a,b..e]),
  // bottom (4) and walls (5-8, joined by [b,f], [c,g], [d,h], [e,i]); the two closed Type 2
  // cycles f-b-a-d-h and g-c-a-e-i bound the diagonal cuts, each pillowed from both sides
  // (4 level 3 sheets). Each quarter of the house is then a triangular prism of 3 x 2 hexes.
  std::string path = std::string(FUNSHEET_SOURCE_DIR) + "/corpus/house.off";
  BRep house = read_model(path);
  ASSERT_EQ(house.surfaces.size(), 9u);
  Plan plan;
  plan.cuts = {{{{0, 0, 0}, {0, 0, 1}, {1, 1, 2}, {2, 2, 1}, {2, 2, 0}}, 0},
               {{{2, 0, 0}, {2, 0, 1}, {1, 1, 2}, {0, 2, 1}, {0, 2, 0}}, 1}};
  plan.sheets = {level1({0, 1, 2, 3}, "roof"), level1({4}, "bottom"), level1({5, 6, 7, 8}, "walls"),
                 level3(0, 1, "cut 0 +"),      level3(0, -1, "cut 0 -"),  level3(1, 1, "cut 1 +"),
                 level3(1, -1, "cut 1 -")};
  GenerateOptions opt;
  opt.refine = 2;
  GenerateResult r = generate_from_plan(house, plan, opt);
  EXPECT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_TRUE(r.is_fundamental);
  for (auto& v : r.violations) ADD_FAILURE() << v;
  EXPECT_EQ(r.blocks.num_hexes(), 24);
  EXPECT_TRUE(r.blocks_fundamental);
  for (auto& k : r.kept) ADD_FAILURE() << "kept sheet " << k.sheet << ": " << k.reason;
}

TEST(GeneratePlan, ThreeCutsThroughOneLineAreAllPillowed) {
  // Three cuts of the box [0,2]^3 through the line x = y = 1: the planes x = 1, y = 1 and
  // x = y (the configuration of Fig. 17, where two extension cuts and a cycle's cut meet
  // along one line). Each cut is a whole section of the box, so its quad set is bordered by
  // the boundary alone, and every pillow must be accepted. Pillowing along x = 1 adds, at
  // that line, one face joining the parts of BOTH other cuts (y = 1 and x = y): a face on
  // two cuts at once, which a single face label cannot say; losing it for one cut leaves a
  // hole in that cut's quad set.
  BRep box = funsheet::testing::box_brep(2, 2, 2);
  Plan plan;
  plan.cuts = {{{{1, 0, 0}, {1, 2, 0}, {1, 2, 2}, {1, 0, 2}}, 0},
               {{{0, 1, 0}, {0, 1, 2}, {2, 1, 2}, {2, 1, 0}}, 1},
               {{{0, 0, 0}, {2, 2, 0}, {2, 2, 2}, {0, 0, 2}}, 2}};
  for (int s = 0; s < 6; ++s) plan.sheets.push_back(level1({s}, "surface " + std::to_string(s)));
  for (int c = 0; c < 3; ++c)
    for (int side : {1, -1}) plan.sheets.push_back(level3(c, side, "cut " + std::to_string(c) + (side > 0 ? " +" : " -")));
  GenerateOptions opt;
  opt.refine = 1;
  GenerateResult r = generate_from_plan(box, plan, opt);
  EXPECT_EQ(r.failure.rfind("step 4 stopped", 0), std::string::npos) << r.failure;
  EXPECT_EQ(r.inserted, (std::array<int, 3>{6, 0, 6}));
}

TEST(GenerateQuality, PyramidRefinedMinimumIsTheBoundAtItsV3BCorners) {
  // The Fig. 12 pyramid (base [-1,1]^2, apex (0,0,1)) under the paper's greedy: the base
  // corners (1,1,0) and (-1,-1,0) are V3B, two hexes each, split by an edge b in the base
  // plane; each hex's corner there has edges along a base edge a, b and the lateral (Type 2)
  // edge c = (-1,-1,1)/sqrt(3). With a = (0,-1,0) and b at angle t from a in the base,
  // det(a, b, c) = sin(t)/sqrt(3) for one hex and cos(t)/sqrt(3) for the other: the smaller
  // is at most 1/sqrt(6) = 0.408 (t = 45 degrees), whatever the smoothing does. So the
  // refined minimum scaled Jacobian can reach, and cannot pass, 1/sqrt(6).
  BRep b = read_model(std::string(FUNSHEET_SOURCE_DIR) + "/corpus/pyramid.off");
  classify::ClassifyOptions co;
  GenerateOptions go;
  go.refine = 2;
  GenerateResult r = funsheet::generate::generate(b, co, go);
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_LE(r.refined_quality.min_scaled_jacobian, 1 / std::sqrt(6.0) + 1e-9);
  EXPECT_GT(r.refined_quality.min_scaled_jacobian, 1 / std::sqrt(6.0) - 1e-3);
}

TEST(GenerateFig17, HouseCornerUnderTheDerivedTableGivesAFundamentalBlockMesh) {
  // Fig. 17: the Fig. 15 house with the corner cube [0,.5]^3 removed. The derived greedy
  // makes the roof's Type 2 cycles as in Fig. 15; the cycle h-d-a-b-(0,0,.5) is open and
  // closed by the section of its plane x = y, which runs along the notch's concave edge
  // (.5,.5,0)-(.5,.5,.5), bisecting its 270 degrees: that virtual curve is the model curve,
  // so it is Type 2 (vertex 5 then (2,3,3) = V3D, vertex 12 (2,1,1) = V3B). Fun sheets, by
  // hand: level 1 roof, bottom, walls (3); level 2 the two notch faces at x = .5 and y = .5
  // glued across that Type 2 curve with their extensions above the notch, and the notch top
  // z = .5 with its extension (2); level 3 both sides of the two roof cycles' cuts (4), the
  // other side of the z = .5 extension (1) and the inner side of the two wrapped extensions
  // (1): 3/2/6.
  BRep b = read_model(std::string(FUNSHEET_SOURCE_DIR) + "/corpus/house_corner.off");
  classify::ClassifyOptions co;
  co.rules = classify::Rules::derived;
  classify::Classification c = classify::classify(b, co);
  ASSERT_TRUE(c.valid);
  for (size_t k = 0; k < b.curves.size(); ++k)
    if (classify::curve_name(b, static_cast<int>(k)) == "[5,12]") { EXPECT_EQ(c.types[k], 2); }
  EXPECT_EQ(classify::describe_vertex(b, b.point_vertex[5], c.types, co.rules), "V3D");
  EXPECT_EQ(classify::describe_vertex(b, b.point_vertex[12], c.types, co.rules), "V3B");
  GenerateOptions go;
  go.refine = 2;
  GenerateResult r = funsheet::generate::generate(b, co, go);
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_EQ(r.inserted, (std::array<int, 3>{3, 2, 6}));
  EXPECT_TRUE(r.is_fundamental);
  EXPECT_TRUE(r.blocks_fundamental);
  for (auto& k : r.kept) ADD_FAILURE() << "kept sheet " << k.sheet << ": " << k.reason;
  EXPECT_EQ(r.blocks_quality.inverted, 0);
  EXPECT_GT(r.refined_quality.min_scaled_jacobian, 0);
}

TEST(GenerateFacingExtensions, ZProfileUnderTheDerivedTableGivesThirtyTwoFundamentalBlocks) {
  // The Z profile (spec/classify_models.hpp) with Type 3 at both concave curves: its two
  // extensions on y = 4 face each other over one rectangle, embedded once (Cut::faces_of),
  // each face's level 2 sheet pillowed on its own side. Before, the PLC held the rectangle's
  // triangles twice and was refused. Blocks, by hand: in (x, y) the bottom bar is crossed
  // by the sheets y = 0+, y = 4- (2 rows) and x = 0+, 3-, 3+, 7- (4 columns), the top bar by
  // y = 4+, 8- and x = 3+, 7-, 7+, 10-: 8 + 8, times 2 layers along z: 32.
  BRep b = funsheet::testmodels::z_profile().brep("z_profile");
  classify::ClassifyOptions co;
  co.rules = classify::Rules::derived;
  GenerateOptions go;
  go.refine = 2;
  GenerateResult r = funsheet::generate::generate(b, co, go);
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_EQ(r.inserted, (std::array<int, 3>{6, 4, 2}));
  EXPECT_TRUE(r.is_fundamental);
  for (auto& v : r.violations) ADD_FAILURE() << v;
  EXPECT_EQ(r.blocks.num_hexes(), 32);
  EXPECT_TRUE(r.blocks_fundamental);
  for (auto& k : r.kept) ADD_FAILURE() << "kept sheet " << k.sheet << ": " << k.reason;
  EXPECT_EQ(r.blocks_quality.inverted, 0);
}
