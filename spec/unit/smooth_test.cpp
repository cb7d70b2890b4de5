// Smoothing: node entities from labels, projection targets, the Laplacian and the
// optimisation-based untangler/smoother on jittered and tangled grids.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "geom_generators.hpp"
#include "mesh/grid.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"
#include "model/brep.hpp"
#include "mesh/reference_hex.hpp"
#include "ops/node_entities.hpp"
#include "ops/pillow.hpp"
#include "ops/projection.hpp"
#include "ops/quality.hpp"
#include "ops/smooth.hpp"

using namespace funsheet;
using funsheet::testing::box_side_labels;
using funsheet::testing::jittered_grid;

namespace {

// Distance of p to the box side with label s (2a: x_a = 0, 2a+1: x_a = size_a).
double side_distance(const Vec3& p, int s, const Vec3& size) {
  int a = s / 2;
  return std::abs(p[a] - (s % 2 ? size[a] : 0.0));
}

// Every boundary node lies on every side it is labelled with, and vertices did not move.
void expect_on_entities(const HexMesh& before, const HexMesh& after, const FaceLabels& labels,
                        const Vec3& size) {
  Topology t = build_topology(before);
  auto ent = node_surface_labels(before, t, labels);
  for (Index v = 0; v < after.num_nodes(); ++v) {
    for (int s : ent[v]) EXPECT_LT(side_distance(after.nodes[v], s, size), 1e-9) << "node " << v;
    if (ent[v].size() >= 3) {
      EXPECT_EQ(after.nodes[v], before.nodes[v]) << "vertex " << v;
    }
  }
}

// The unit cube as a BRep: 6 square polygons, surface s = side s of box_side_labels (2a:
// x_a = 0, 2a+1: x_a = 1), its 12 curves.
BRep unit_cube_brep() {
  BRep b;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) b.points.push_back({double(i), double(j), double(k)});
  auto id = [](int i, int j, int k) { return Index(k * 4 + j * 2 + i); };
  b.polygons = {{id(0, 0, 0), id(0, 0, 1), id(0, 1, 1), id(0, 1, 0)},   // x = 0
                {id(1, 0, 0), id(1, 1, 0), id(1, 1, 1), id(1, 0, 1)},   // x = 1
                {id(0, 0, 0), id(1, 0, 0), id(1, 0, 1), id(0, 0, 1)},   // y = 0
                {id(0, 1, 0), id(0, 1, 1), id(1, 1, 1), id(1, 1, 0)},   // y = 1
                {id(0, 0, 0), id(0, 1, 0), id(1, 1, 0), id(1, 0, 0)},   // z = 0
                {id(0, 0, 1), id(1, 0, 1), id(1, 1, 1), id(0, 1, 1)}};  // z = 1
  for (int s = 0; s < 6; ++s) {
    BRep::Surface S;
    S.polygons = {Index(s)};
    Vec3 n{0, 0, 0};
    const_cast<double&>(s / 2 == 0 ? n.x : s / 2 == 1 ? n.y : n.z) = s % 2 ? 1 : -1;
    S.normal = n;
    b.surfaces.push_back(S);
    b.polygon_surface.push_back(s);
  }
  // The 12 edges: for each axis a, the 4 edges along a at the sides of the other two axes.
  for (int a = 0; a < 3; ++a)
    for (int s1 = 0; s1 < 2; ++s1)
      for (int s2 = 0; s2 < 2; ++s2) {
        int b1 = (a + 1) % 3, b2 = (a + 2) % 3;
        std::array<int, 3> lo{}, hi{};
        lo[b1] = hi[b1] = s1;
        lo[b2] = hi[b2] = s2;
        hi[a] = 1;
        BRep::Curve c;
        c.surfaces = {2 * b1 + s1, 2 * b2 + s2};
        c.points = {id(lo[0], lo[1], lo[2]), id(hi[0], hi[1], hi[2])};
        b.curves.push_back(c);
      }
  return b;
}

}  // namespace

TEST(NodeEntities, BoxGridVerticesCurvesSurfacesVolume) {
  // 3 x 4 x 5 grid: 8 vertices; curve nodes: 4 (nx-1) + 4 (ny-1) + 4 (nz-1) = 8 + 12 + 16;
  // surface nodes: 2[(nx-1)(ny-1) + (ny-1)(nz-1) + (nx-1)(nz-1)] = 2[6 + 12 + 8];
  // volume nodes: (nx-1)(ny-1)(nz-1) = 24.
  HexMesh m = box_grid(3, 4, 5);
  Topology t = build_topology(m);
  for (const FaceLabels& l : {box_side_labels(m), labels_by_feature_angle(m, t)}) {
    auto ent = node_surface_labels(m, t, l);
    std::array<int, 4> count{};
    for (auto& e : ent) count[entity_dimension(e)]++;
    EXPECT_EQ(count[0], 8);
    EXPECT_EQ(count[1], 36);
    EXPECT_EQ(count[2], 52);
    EXPECT_EQ(count[3], 24);
  }
  // Feature-angle labels find the 6 sides (face labels 0..5, each side one label).
  FaceLabels l = labels_by_feature_angle(m, t);
  std::set<int> ids;
  for (Index f : t.boundary_faces) ids.insert(l[t.face_hexes[f][0].hex][t.face_hexes[f][0].local]);
  EXPECT_EQ(ids.size(), 6u);
}

TEST(NodeEntities, UnlabelledBoundaryFaceIsAnError) {
  HexMesh m = box_grid(1, 1, 1);
  FaceLabels l = box_side_labels(m);
  l[0][3] = kNoLabel;
  EXPECT_THROW(node_surface_labels(m, build_topology(m), l), Error);
}

TEST(Projection, MeshTargetsProjectOntoSidesAndEdges) {
  HexMesh m = box_grid(2, 2, 2);
  FaceLabels l = box_side_labels(m);
  Projector p = Projector::from_mesh(m, build_topology(m), l);
  // Side 1 is x = 1: (3, 0.3, 0.6) projects to (1, 0.3, 0.6), normal +-x.
  Vec3 n;
  Vec3 q = p.project_to_surface(1, {3, 0.3, 0.6}, &n);
  EXPECT_NEAR(norm(q - Vec3{1, 0.3, 0.6}), 0, 1e-12);
  EXPECT_NEAR(std::abs(n.x), 1, 1e-12);
  // Outside the side's square the closest point is on its border: (3, 2, 0.5) -> (1, 1, 0.5).
  EXPECT_NEAR(norm(p.project_to_surface(1, {3, 2, 0.5}) - Vec3{1, 1, 0.5}), 0, 1e-12);
  // The curve between sides 1 (x = 1) and 3 (y = 1) is the segment x = y = 1.
  EXPECT_TRUE(p.has_curve(1, 3));
  EXPECT_TRUE(p.has_curve(3, 1));
  EXPECT_FALSE(p.has_curve(0, 1));  // opposite sides do not meet
  Vec3 tg;
  q = p.project_to_curve(3, 1, {2, 3, 0.25}, &tg);
  EXPECT_NEAR(norm(q - Vec3{1, 1, 0.25}), 0, 1e-12);
  EXPECT_NEAR(std::abs(tg.z), 1, 1e-12);
}

TEST(Projection, BrepTargetsOfACube) {
  BRep b = unit_cube_brep();
  Projector p = Projector::from_brep(b);
  for (int s = 0; s < 6; ++s) EXPECT_TRUE(p.has_surface(s));
  EXPECT_NEAR(norm(p.project_to_surface(5, {0.2, 0.7, 4}) - Vec3{0.2, 0.7, 1}), 0, 1e-12);
  EXPECT_NEAR(norm(p.project_to_curve(1, 3, {5, 5, 0.5}) - Vec3{1, 1, 0.5}), 0, 1e-12);
  EXPECT_TRUE(p.has_curve(0, 3));
  EXPECT_FALSE(p.has_curve(0, 1));  // opposite sides
  EXPECT_THROW(p.project_to_curve(0, 1, {0, 0, 0}), Error);
}

TEST(Projection, TriangulatesANonConvexPolygon) {
  // An L of area 3 (unit squares (0,0), (1,0), (0,1)), counter-clockwise, with a collinear
  // point (1,0,0) on the bottom side: 7 points, at most n - 2 = 5 triangles covering it.
  std::vector<Vec3> L = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  auto tris = triangulate_polygon(L, {0, 0, 1});
  double area = 0;
  for (auto [a, b, c] : tris) {
    double z = cross(L[b] - L[a], L[c] - L[a]).z / 2;
    EXPECT_GT(z, 0);  // same orientation as the polygon, none degenerate
    area += z;
  }
  EXPECT_NEAR(area, 3.0, 1e-12);
  EXPECT_LE(tris.size(), 5u);
  EXPECT_GE(tris.size(), 4u);
  std::vector<Vec3> bowtie = {{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_THROW(triangulate_polygon(bowtie, {0, 0, 1}), Error);
}

TEST(Smooth, LaplacianRestoresAUniformGrid) {
  // The uniform grid is the fixed point of the Laplacian with boundary nodes sliding on the
  // box's sides and curves (each node the mean of its neighbours along each axis).
  std::mt19937 rng(7);
  Vec3 size{2, 1, 1};
  HexMesh m = jittered_grid(4, 3, 3, size, 0.3, rng);
  HexMesh ref = box_grid(4, 3, 3, size);
  FaceLabels l = box_side_labels(m);
  Projector p = Projector::from_mesh(m, build_topology(m), l);
  HexMesh start = m;
  SmoothOptions o;
  o.method = SmoothMethod::Laplacian;
  o.iterations = 400;
  o.tolerance = 0;
  SmoothReport r = smooth(m, l, p, o);
  EXPECT_EQ(r.sweeps, 400);
  double err = 0;
  for (Index v = 0; v < m.num_nodes(); ++v) err = std::max(err, norm(m.nodes[v] - ref.nodes[v]));
  EXPECT_LT(err, 1e-3);
  expect_on_entities(start, m, l, size);
}

TEST(Smooth, JitteredGridStaysValidAndItsMinimumDoesNotDecrease) {
  std::mt19937 rng(11);
  for (int rep = 0; rep < 3; ++rep) {
    Vec3 size{1.5, 1, 2};
    HexMesh m = jittered_grid(4, 4, 5, size, 0.25, rng);
    FaceLabels l = box_side_labels(m);
    ASSERT_EQ(summarize_quality(m).inverted, 0) << "the start must be valid";
    HexMesh start = m;
    Projector p = Projector::from_mesh(m, build_topology(m), l);
    SmoothReport r = smooth(m, l, p);
    EXPECT_GE(r.after.min_scaled_jacobian, r.before.min_scaled_jacobian);
    EXPECT_GT(r.after.mean_scaled_jacobian, r.before.mean_scaled_jacobian);
    EXPECT_EQ(r.after.inverted, 0);
    EXPECT_TRUE(validate(m, build_topology(m)).empty());
    expect_on_entities(start, m, l, size);
    std::printf("jittered: min %.3f -> %.3f, mean %.3f -> %.3f, %d sweeps\n",
                r.before.min_scaled_jacobian, r.after.min_scaled_jacobian,
                r.before.mean_scaled_jacobian, r.after.mean_scaled_jacobian, r.sweeps);
  }
}

TEST(Smooth, KeptEntitiesStayAndTheRestSmooths) {
  // The jittered grid of the test above, with the nodes of side x = 0 (label 0) and of the
  // edge between sides y = 0 and z = 0 (labels 2, 4) kept: those nodes stay exactly where
  // they are, the other boundary nodes still move within their sides, and the minimum does
  // not decrease.
  std::mt19937 rng(11);
  Vec3 size{1.5, 1, 2};
  HexMesh m = jittered_grid(4, 4, 5, size, 0.25, rng);
  FaceLabels l = box_side_labels(m);
  HexMesh start = m;
  const Topology t = build_topology(m);
  const auto ent = node_surface_labels(m, t, l);
  Projector p = Projector::from_mesh(m, t, l);
  SmoothOptions o;
  auto kept = [](const std::vector<int>& e) { return e == std::vector<int>{0} || e == std::vector<int>{2, 4}; };
  o.keep = kept;
  SmoothReport r = smooth(m, l, p, o);
  EXPECT_GE(r.after.min_scaled_jacobian, r.before.min_scaled_jacobian);
  EXPECT_EQ(r.after.inverted, 0);
  expect_on_entities(start, m, l, size);
  int stayed = 0, moved = 0;
  for (Index v = 0; v < m.num_nodes(); ++v) {
    if (kept(ent[v])) {
      EXPECT_EQ(m.nodes[v], start.nodes[v]) << "kept node " << v;
      ++stayed;
    } else if (ent[v].size() == 1 && !(m.nodes[v] == start.nodes[v])) {
      ++moved;
    }
  }
  EXPECT_EQ(stayed, 3 * 4 + 3);  // side x = 0: 3 x 4 inner nodes; the edge: 3 inner nodes
  EXPECT_GT(moved, 0);
}

TEST(Smooth, UntanglesAGridWithInteriorNodesMovedFar) {
  std::mt19937 rng(3);
  Vec3 size{1, 1, 1};
  HexMesh m = box_grid(5, 5, 5, size);
  // Move 6 interior nodes by 1.5 to 2.5 cells in random directions: many inverted hexes.
  std::uniform_int_distribution<int> pick(1, 4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 6; ++k) {
    Index v = (pick(rng) * 6 + pick(rng)) * 6 + pick(rng);
    Vec3 d = normalized(Vec3{u(rng), u(rng), u(rng)}) * (0.2 * (1.5 + (k % 3) * 0.5));
    m.nodes[v] += d;
  }
  FaceLabels l = box_side_labels(m);
  HexMesh start = m;
  Projector p = Projector::from_mesh(m, build_topology(m), l);
  SmoothReport r = smooth(m, l, p);
  EXPECT_GT(r.before.inverted, 0);
  EXPECT_EQ(r.after.inverted, 0);
  EXPECT_GT(r.after.min_scaled_jacobian, 0);
  EXPECT_GT(r.untangling_sweeps, 0);
  expect_on_entities(start, m, l, size);
  std::printf("tangled: inverted %d -> %d, min %.3f -> %.3f, mean %.3f -> %.3f, %d sweeps\n",
              r.before.inverted, r.after.inverted, r.before.min_scaled_jacobian,
              r.after.min_scaled_jacobian, r.before.mean_scaled_jacobian,
              r.after.mean_scaled_jacobian, r.sweeps);
}

TEST(Smooth, ProjectsOffSurfaceNodesOntoTheModelAndUntangles) {
  // A 4^3 grid of the unit cube whose boundary nodes were pushed off their sides (inwards
  // and outwards by up to 0.6 of a cell) and interior nodes jittered: smoothing against the
  // cube's BRep puts every boundary node back on its sides, vertices on the corners, and
  // leaves no inverted hex.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.6 * 0.25, 0.6 * 0.25);
  HexMesh m = box_grid(4, 4, 4);
  FaceLabels l = box_side_labels(m);
  Topology t = build_topology(m);
  auto ent = node_surface_labels(m, t, l);
  HexMesh exact = m;
  for (Index v = 0; v < m.num_nodes(); ++v)
    if (ent[v].size() < 3) m.nodes[v] += Vec3{u(rng), u(rng), u(rng)};
  Projector p = Projector::from_brep(unit_cube_brep());
  SmoothReport r = smooth(m, l, p);
  EXPECT_GT(r.before.inverted, 0);
  EXPECT_EQ(r.after.inverted, 0);
  expect_on_entities(exact, m, l, {1, 1, 1});
  std::printf("off-surface: inverted %d -> %d, min %.3f -> %.3f, mean %.3f -> %.3f\n",
              r.before.inverted, r.after.inverted, r.before.min_scaled_jacobian,
              r.after.min_scaled_jacobian, r.before.mean_scaled_jacobian,
              r.after.mean_scaled_jacobian);
}

TEST(Smooth, SurfaceWithoutTargetIsAnError) {
  HexMesh m = box_grid(2, 2, 2);
  FaceLabels l = box_side_labels(m);
  BRep b = unit_cube_brep();
  b.surfaces.pop_back();  // no surface 5
  Projector p = Projector::from_brep(b);
  EXPECT_THROW(smooth(m, l, p), Error);
}

TEST(Smooth, PatchBorderInsideAPlane) {
  // Pillowing two boundary quads of hex 0 of a 1 x 1 x 2 grid (its y = 0 and x = 0 faces)
  // puts the patch's border inside the planes x = 0 and y = 0. The new layer then has hexes
  // with two adjacent faces on one plane: at a corner on their common edge the three frame
  // edges lie in that plane, so that corner's Jacobian is 0 for every position of the nodes
  // on their surfaces. Smoothing cannot fix it and must say so (inverted > 0), not hide it.
  // (Found by GeomProps.PillowThenSmooth...; the generator pillows along curves instead.)
  HexMesh m = box_grid(1, 1, 2);
  FaceLabels l = box_side_labels(m);
  std::vector<HexFace> F{{0, 2}, {0, 0}};
  ASSERT_TRUE(pillow(m, l, F).ok());
  Topology t = build_topology(m);
  // Some hex has two faces sharing an edge both labelled with the same side.
  bool doublet = false;
  for (Index h = 0; h < m.num_hexes(); ++h)
    for (int e = 0; e < 12; ++e) {
      auto [a, b] = ref::edge_faces(e);
      Index fa = t.hex_faces[h][a], fb = t.hex_faces[h][b];
      doublet |= t.is_boundary_face[fa] && t.is_boundary_face[fb] && l[h][a] == l[h][b];
    }
  ASSERT_TRUE(doublet);
  Projector p = Projector::from_mesh(m, t, l);
  SmoothReport r = smooth(m, l, p);
  EXPECT_GT(r.after.inverted, 0);
  EXPECT_LT(std::abs(r.after.min_scaled_jacobian), 1e-9);
}
