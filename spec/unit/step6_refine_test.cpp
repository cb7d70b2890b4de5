// Step 6 (generate/step6_refine.cpp): which block meshes are refined to the Hausdorff tolerance
// and which at k = 1 only.
#include <gtest/gtest.h>

#include <cmath>

#include "generate/steps.hpp"
#include "mesh/grid.hpp"
#include "ops/projection.hpp"
#include "ops/quality.hpp"
#include "unit/plc_fixtures.hpp"

using namespace funsheet;
using namespace funsheet::generate;

namespace {

/// The unit cube's one block, labelled face by face with the box's surfaces 0..5 (any labels
/// will do at k = 1: they are copied).
BlockStage one_block(bool inverted) {
  BlockStage b;
  b.blocks = box_grid(1, 1, 1);
  if (inverted) {  // bottom and top swapped: every corner's Jacobian negative
    Hex& h = b.blocks.hexes[0];
    h = {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]};
  }
  b.block_labels = {{0, 1, 2, 3, 4, 5}};
  b.blocks_quality = summarize_quality(b.blocks);
  return b;
}

}  // namespace

TEST(Step6, InvertedBlocksAreRefinedAtKOneOnlyAndSaySo) {
  const BRep model = funsheet::testing::box_brep();
  const Projector targets = Projector::from_brep(model);
  const BlockStage b = one_block(true);
  ASSERT_EQ(b.blocks_quality.inverted, 1);
  const RefinedStage R = funsheet::generate::detail::refine_step(model, b, ExtractStage{}, targets, GenerateOptions{}, nullptr);
  EXPECT_EQ(R.refine_k, 1);
  EXPECT_EQ(R.refined.num_hexes(), 1);
  EXPECT_EQ(R.refine_rounds, 0);
  EXPECT_TRUE(std::isnan(R.hausdorff));
  EXPECT_NE(R.refine_skipped.find("1 of 1 blocks inverted after smoothing (status inverted)"), std::string::npos)
      << R.refine_skipped;
}

TEST(Step6, ValidBlocksAreRefinedToTheTolerance) {
  const BRep model = funsheet::testing::box_brep();
  const Projector targets = Projector::from_brep(model);
  const BlockStage b = one_block(false);
  ASSERT_EQ(b.blocks_quality.inverted, 0);
  const RefinedStage R = funsheet::generate::detail::refine_step(model, b, ExtractStage{}, targets, GenerateOptions{}, nullptr);
  EXPECT_TRUE(R.refine_skipped.empty()) << R.refine_skipped;
  EXPECT_GE(R.refine_rounds, 1);
  EXPECT_FALSE(std::isnan(R.hausdorff));
  EXPECT_EQ(R.refined_quality.inverted, 0);
}
