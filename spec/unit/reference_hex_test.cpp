// The reference-hex table checked by property (not by comparing with a copy of itself).
#include <gtest/gtest.h>

#include <set>

#include "mesh/reference_hex.hpp"

using namespace funsheet;

namespace {
Vec3 corner(int c) { return {double(ref::kCorner[c][0]), double(ref::kCorner[c][1]), double(ref::kCorner[c][2])}; }
}  // namespace

TEST(ReferenceHex, EdgesJoinCornersDifferingInOneCoordinate) {
  std::set<std::pair<int, int>> seen;
  for (int e = 0; e < 12; ++e) {
    auto [a, b] = ref::kEdges[e];
    Vec3 d = corner(b) - corner(a);
    EXPECT_DOUBLE_EQ(norm(d), 1.0) << "edge " << e;
    // The edge runs along its group's axis.
    EXPECT_DOUBLE_EQ(std::abs(d[ref::edge_group(e)]), 1.0) << "edge " << e;
    EXPECT_TRUE(seen.insert({std::min(a, b), std::max(a, b)}).second) << "edge " << e << " repeated";
  }
  EXPECT_EQ(seen.size(), 12u);
}

TEST(ReferenceHex, EdgesOfAGroupArePairwiseNonAdjacent) {  // paper Fig. 1
  for (int g = 0; g < 3; ++g)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        auto a = ref::kEdges[4 * g + i], b = ref::kEdges[4 * g + j];
        EXPECT_TRUE(a[0] != b[0] && a[0] != b[1] && a[1] != b[0] && a[1] != b[1])
            << "group " << g << " edges " << i << "," << j << " share a node";
      }
}

TEST(ReferenceHex, OppositeFacesShareNoNodeAndCoverTheHex) {
  for (int a = 0; a < 3; ++a) {
    std::set<int> nodes;
    for (int n : ref::kFaces[2 * a]) nodes.insert(n);
    for (int n : ref::kFaces[2 * a + 1]) EXPECT_FALSE(nodes.count(n)) << "axis " << a;
    for (int n : ref::kFaces[2 * a + 1]) nodes.insert(n);
    EXPECT_EQ(nodes.size(), 8u);
    EXPECT_EQ(ref::opposite_face(2 * a), 2 * a + 1);
  }
}

TEST(ReferenceHex, FacesAreOrthogonalToTheirAxisAndOutward) {
  Vec3 centre{0.5, 0.5, 0.5};
  for (int f = 0; f < 6; ++f) {
    const auto& q = ref::kFaces[f];
    Vec3 n = cross(corner(q[1]) - corner(q[0]), corner(q[2]) - corner(q[0]));
    Vec3 mid = (corner(q[0]) + corner(q[1]) + corner(q[2]) + corner(q[3])) / 4.0;
    EXPECT_GT(dot(n, mid - centre), 0) << "face " << f << " is not outward";
    EXPECT_DOUBLE_EQ(std::abs(n[ref::face_axis(f)]), 1.0) << "face " << f;
    // Planar and all 4 corners on the face's plane.
    for (int k = 0; k < 4; ++k) EXPECT_DOUBLE_EQ(dot(n, corner(q[k]) - corner(q[0])), 0.0);
  }
}

TEST(ReferenceHex, EachEdgeIsInExactlyTwoFacesAndFaceSidesAreEdges) {
  int count[12] = {};
  for (int f = 0; f < 6; ++f)
    for (int e : ref::face_edges(f)) {
      ASSERT_GE(e, 0) << "face " << f << " has a side that is not an edge";
      ++count[e];
      // A face's edges belong to the two groups other than its axis.
      EXPECT_NE(ref::edge_group(e), ref::face_axis(f));
    }
  for (int e = 0; e < 12; ++e) {
    EXPECT_EQ(count[e], 2) << "edge " << e;
    auto ef = ref::edge_faces(e);
    EXPECT_NE(ef[0], -1);
    EXPECT_NE(ef[1], -1);
  }
}

TEST(ReferenceHex, OppositeOrientationOfGluedFaces) {
  // Each edge is traversed in opposite directions by its two faces (consistent orientation).
  for (int e = 0; e < 12; ++e) {
    int dir = 0;
    for (int f = 0; f < 6; ++f)
      for (int k = 0; k < 4; ++k) {
        int a = ref::kFaces[f][k], b = ref::kFaces[f][(k + 1) % 4];
        if (a == ref::kEdges[e][0] && b == ref::kEdges[e][1]) ++dir;
        if (b == ref::kEdges[e][0] && a == ref::kEdges[e][1]) --dir;
      }
    EXPECT_EQ(dir, 0) << "edge " << e;
  }
}

TEST(ReferenceHex, CornerNeighboursAndJacobianFrames) {
  for (int c = 0; c < 8; ++c) {
    for (int a = 0; a < 3; ++a) {
      int n = ref::kCornerNeighbours[c][a];
      int e = ref::local_edge(c, n);
      ASSERT_GE(e, 0);
      EXPECT_EQ(ref::edge_group(e), a);
    }
    const auto& f = ref::kJacobianFrame[c];
    Vec3 p = corner(c);
    double det = dot(corner(f[0]) - p, cross(corner(f[1]) - p, corner(f[2]) - p));
    EXPECT_DOUBLE_EQ(det, 1.0) << "corner " << c << " frame is not right-handed";
    for (int k = 0; k < 3; ++k) EXPECT_GE(ref::local_edge(c, f[k]), 0);
  }
}
