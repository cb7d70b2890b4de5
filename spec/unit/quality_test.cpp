// Verdict's hex Jacobian and scaled Jacobian on hexes whose values follow by hand, and the
// summary (min / mean / histogram / inverted count).
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/grid.hpp"
#include "ops/quality.hpp"

using namespace funsheet;

namespace {
// A single parallelepiped spanned by a, b, c from the origin, VTK order.
HexMesh parallelepiped(Vec3 a, Vec3 b, Vec3 c) {
  HexMesh m;
  Vec3 o{0, 0, 0};
  for (Vec3 p : {o, a, a + b, b, c, a + c, a + b + c, b + c}) m.add_node(p);
  m.add_hex({0, 1, 2, 3, 4, 5, 6, 7});
  return m;
}
}  // namespace

TEST(Quality, BoxJacobianIsItsVolumeAndScaledJacobianIsOne) {
  // Every corner frame of a 2 x 3 x 4 box is (2,3,4)-orthogonal: det 24, lengths 2*3*4.
  // The centre axes are 4x the edges: det 64*24, over 64 -> 24.
  HexMesh m = box_grid(1, 1, 1, {2, 3, 4});
  EXPECT_DOUBLE_EQ(hex_jacobian(m, 0), 24.0);
  auto q = summarize_quality(m);
  EXPECT_DOUBLE_EQ(q.min_scaled_jacobian, 1.0);
  EXPECT_DOUBLE_EQ(q.mean_scaled_jacobian, 1.0);
  EXPECT_EQ(q.inverted, 0);
  EXPECT_EQ(q.histogram[kHistogramBins - 1], 1);  // 1.0 falls into the last bin
}

TEST(Quality, ShearedHexScaledJacobianIsTheCosine) {
  // Edge vectors (1,0,0), (0,1,0), (t,0,1): every frame has |det| = 1 and lengths
  // 1, 1, sqrt(1+t^2), so the scaled Jacobian is 1/sqrt(1+t^2) at every corner and centre.
  for (double t : {0.0, 0.5, 1.0, 3.0}) {
    HexMesh m = parallelepiped({1, 0, 0}, {0, 1, 0}, {t, 0, 1});
    auto q = summarize_quality(m);
    EXPECT_NEAR(q.min_scaled_jacobian, 1.0 / std::sqrt(1 + t * t), 1e-14) << t;
    EXPECT_NEAR(hex_jacobian(m, 0), 1.0, 1e-14);
  }
}

TEST(Quality, MirroredHexIsInverted) {
  // c = (0,0,-1): the frames are left-handed, det -1, lengths 1: scaled Jacobian -1.
  HexMesh m = parallelepiped({1, 0, 0}, {0, 1, 0}, {0, 0, -1});
  auto q = summarize_quality(m);
  EXPECT_DOUBLE_EQ(q.min_scaled_jacobian, -1.0);
  EXPECT_EQ(q.inverted, 1);
  EXPECT_EQ(q.histogram[0], 1);
  EXPECT_EQ(q.worst_hex, 0);
}

TEST(Quality, OneCollapsedCornerMakesTheWorstHex) {
  // 2 x 1 x 1 grid; moving node 4 of hex 0 onto node 0 collapses an edge: that corner's
  // frame has a zero-length edge, so its scaled Jacobian is 0 (degenerate, counted inverted).
  HexMesh m = box_grid(2, 1, 1);
  m.nodes[m.hexes[0][4]] = m.nodes[m.hexes[0][0]];
  auto q = summarize_quality(m);
  EXPECT_EQ(q.worst_hex, 0);
  EXPECT_DOUBLE_EQ(q.min_scaled_jacobian, 0.0);
  EXPECT_EQ(q.inverted, 1);
  EXPECT_DOUBLE_EQ(q.max_scaled_jacobian, 1.0);
  // Mean of 0 and 1.
  EXPECT_DOUBLE_EQ(q.mean_scaled_jacobian, 0.5);
  // Histogram: bins sum to the hex count; 0.0 is in bin 10 ([0, 0.1)).
  Index total = 0;
  for (Index c : q.histogram) total += c;
  EXPECT_EQ(total, 2);
  EXPECT_EQ(q.histogram[kHistogramBins / 2], 1);
}
