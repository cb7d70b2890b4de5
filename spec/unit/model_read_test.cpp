// Reading models: each kind of bad model is refused with one error line naming the file and
// the problem; surfaces (coplanar merging, feature angle), curves, vertices on small models
// built here, whose BRep is known by construction.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

#include "model/read_model.hpp"

namespace fs = std::filesystem;
using funsheet::BRep;
using funsheet::Error;

namespace {

fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("funsheet_model_read_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string write(const std::string& name, const std::string& text) {
  fs::path p = temp_dir() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

// The unit cube (as corpus/cube.off): 0..3 bottom counter-clockwise from above, 4..7 above.
const char* kCubePoints = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n";
const std::vector<std::string> kCubeFaces = {"4 0 3 2 1", "4 4 5 6 7", "4 0 1 5 4",
                                             "4 1 2 6 5", "4 2 3 7 6", "4 3 0 4 7"};

std::string off(const std::string& points, const std::vector<std::string>& faces) {
  int nv = 0;
  for (char ch : points) nv += ch == '\n';
  std::ostringstream s;
  s << "OFF\n" << nv << ' ' << faces.size() << " 0\n" << points;
  for (const auto& f : faces) s << f << '\n';
  return s.str();
}

// Expect read_model to throw an Error whose single line names the file and contains `what`.
void expect_refused(const std::string& path, const std::string& what) {
  try {
    funsheet::read_model(path);
    ADD_FAILURE() << path << " was accepted; expected: " << what;
  } catch (const Error& e) {
    std::string m = e.what();
    EXPECT_EQ(m.rfind(path + ": ", 0), 0u) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

TEST(ModelRead, TheCubeReads) {
  BRep b = funsheet::read_model(write("cube.off", off(kCubePoints, kCubeFaces)));
  EXPECT_EQ(b.surfaces.size(), 6u);
  EXPECT_EQ(b.curves.size(), 12u);
  EXPECT_EQ(b.vertices.size(), 8u);
  for (const auto& v : b.vertices) EXPECT_EQ(v.valence(), 3);
  // vertices are labelled by the input indices
  for (int i = 0; i < 8; ++i) EXPECT_EQ(b.vertices[b.vertex_at(i)].point, i);
}

TEST(ModelRead, OpenModelIsRefused) {
  auto faces = kCubeFaces;
  faces.pop_back();  // remove the face x = 0: its 4 edges become boundary edges
  expect_refused(write("open.off", off(kCubePoints, faces)), "not closed: 4 boundary edge(s)");
}

TEST(ModelRead, InconsistentOrientationIsRefused) {
  auto faces = kCubeFaces;
  faces[1] = "4 7 6 5 4";  // the top face reversed: its edges run the same way as its neighbours'
  expect_refused(write("flipped.off", off(kCubePoints, faces)), "inconsistently oriented faces");
}

TEST(ModelRead, InwardOrientationIsRefused) {
  std::vector<std::string> faces;
  for (const auto& f : kCubeFaces) {  // every face reversed: consistent, but inward
    std::istringstream s(f);
    int n;
    s >> n;
    std::vector<int> v(n);
    for (int& x : v) s >> x;
    std::string r = std::to_string(n);
    for (int k = n - 1; k >= 0; --k) r += ' ' + std::to_string(v[k]);
    faces.push_back(r);
  }
  expect_refused(write("inward.off", off(kCubePoints, faces)), "oriented inward");
}

TEST(ModelRead, NonManifoldEdgeIsRefused) {
  // Two cubes sharing the edge (1,0,0)-(1,0,1) only: that edge is in 4 faces.
  std::string pts = std::string(kCubePoints) +
                    "2 0 0\n2 -1 0\n1 -1 0\n2 0 1\n2 -1 1\n1 -1 1\n";  // 8..13
  // The second cube [1,2]x[-1,0]x[0,1], faces outward.
  auto faces = kCubeFaces;
  // cube template corners 0..7 -> 10 9 8 1 13 12 11 5
  for (std::string f : {"4 10 1 8 9", "4 13 12 11 5", "4 10 9 12 13", "4 9 8 11 12", "4 8 1 5 11", "4 1 10 13 5"})
    faces.push_back(f);
  expect_refused(write("nm_edge.off", off(pts, faces)), "non-manifold edge (1, 5) shared by 4 faces");
}

TEST(ModelRead, NonManifoldVertexIsRefused) {
  // Two cubes sharing only the vertex (1,1,1) = 6: the second is [1,2]^3.
  std::string pts = std::string(kCubePoints) + "2 1 1\n2 2 1\n1 2 1\n1 1 2\n2 1 2\n2 2 2\n1 2 2\n";  // 8..14
  auto faces = kCubeFaces;
  for (std::string f : {"4 6 10 9 8", "4 11 12 13 14", "4 6 8 12 11", "4 8 9 13 12", "4 9 10 14 13", "4 10 6 11 14"})
    faces.push_back(f);
  expect_refused(write("nm_vertex.off", off(pts, faces)), "non-manifold vertex 6");
}

TEST(ModelRead, SeveralComponentsAreRefused) {
  std::string pts = std::string(kCubePoints) + "3 0 0\n4 0 0\n4 1 0\n3 1 0\n3 0 1\n4 0 1\n4 1 1\n3 1 1\n";
  auto faces = kCubeFaces;
  for (const auto& f : kCubeFaces) {  // the same cube shifted by 3 along x, indices + 8
    std::istringstream s(f);
    int n, x;
    s >> n;
    std::string r = std::to_string(n);
    while (s >> x) r += ' ' + std::to_string(x + 8);
    faces.push_back(r);
  }
  expect_refused(write("two.off", off(pts, faces)), "2 separate components");
}

TEST(ModelRead, DegenerateFaceIsRefused) {
  // Point 8 on the edge 4-5 splits it: the top becomes 4 8 5 6 7 and the needle triangle
  // 8 4 5 (zero area) closes the surface.
  std::string pts = std::string(kCubePoints) + "0.5 0 1\n";
  auto faces = kCubeFaces;
  faces[1] = "5 4 8 5 6 7";
  faces.push_back("3 8 4 5");
  expect_refused(write("needle.off", off(pts, faces)), "degenerate face 6 (zero area)");
  auto faces2 = kCubeFaces;
  faces2[1] = "4 4 5 6 6";
  expect_refused(write("repeat.off", off(kCubePoints, faces2)), "degenerate face 1 (a vertex repeated)");
  // A first face with no vertex (found by scripts/fuzz, fuzz_model: the bounding box was
  // taken from the first face's first vertex before faces were checked).
  auto faces3 = kCubeFaces;
  faces3.insert(faces3.begin(), "0");
  expect_refused(write("empty_face.off", off(kCubePoints, faces3)), "degenerate face 0 (0 vertices)");
}

TEST(ModelRead, NonPlanarFaceIsRefused) {
  std::string pts = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1.25\n0 1 1\n";
  expect_refused(write("warped.off", off(pts, kCubeFaces)), "is not planar");
}

TEST(ModelRead, SelfIntersectionIsRefused) {
  // The cube as 12 triangles with point 6 moved from (1,1,1) to (0.1,0.1,-0.5), below the
  // bottom face: triangle 4 6 7 crosses the plane z = 0 inside the bottom square, through
  // the bottom triangles (which share no point with it). Closed, manifold, consistently
  // oriented: only the self-intersection is wrong.
  std::string pts = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n0.1 0.1 -0.5\n0 1 1\n";
  std::vector<std::string> tris = {"3 0 3 2", "3 0 2 1", "3 4 5 6", "3 4 6 7", "3 0 1 5", "3 0 5 4",
                                   "3 1 2 6", "3 1 6 5", "3 2 3 7", "3 2 7 6", "3 3 0 4", "3 3 4 7"};
  expect_refused(write("selfx.off", off(pts, tris)), "intersects itself");
}

TEST(ModelRead, APolygonThatTriangulatesFlatIsRefusedNotAborted) {
  // Found by scripts/fuzz (fuzz_model; src/model/fuzz/regressions): a pyramid over the base
  // 1 5 4 3 2 = (0,0,0) (-1,2,0) (0,3,0) (1,2,0) (0,8,0), which crosses itself; CGAL
  // triangulated it with a flat triangle, and its self-intersection test's precondition
  // aborted the process.
  const std::string pts = "1 1 2\n0 0 0\n0 8 0\n1 2 0\n0 3 0\n-1 2 0\n";
  const std::vector<std::string> faces = {"5 1 5 4 3 2", "3 1 2 0", "3 2 3 0", "3 3 4 0", "3 4 5 0", "3 5 1 0"};
  expect_refused(write("crossed_base.off", off(pts, faces)), "flat triangle");
}

TEST(ModelRead, EmptyTruncatedUnknownAndMissingFilesAreRefused) {
  expect_refused(write("empty.off", ""), "empty file");
  expect_refused(write("nofaces.off", "OFF\n0 0 0\n"), "empty model (no faces)");
  std::string full = off(kCubePoints, kCubeFaces);
  expect_refused(write("trunc_faces.off", full.substr(0, full.rfind("4 2 3 7 6"))), "truncated: 6 faces declared, 4 lines follow");
  expect_refused(write("trunc_points.off", "OFF\n8 6 0\n0 0 0\n1 0 0\n"), "truncated: 8 vertices declared, 2 lines follow");
  expect_refused(write("badindex.off", off(kCubePoints, {"4 0 3 2 9"})), "refers to vertex 9");
  expect_refused(write("noheader.off", "8 6 0\n"), "not an OFF file");
  expect_refused(write("model.xyz", "whatever"), "unknown model format '.xyz'");
  expect_refused((temp_dir() / "missing.off").string(), "cannot open");
  // binary STL whose header declares 12 triangles but holds 1
  std::string stl(80, ' ');
  stl += std::string("\x0c\0\0\0", 4) + std::string(50, '\0');
  expect_refused(write("trunc.stl", stl), "truncated binary STL: 12 triangles declared");
  expect_refused(write("trunc_ascii.stl", "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"),
                 "truncated ASCII STL");
  expect_refused(write("empty.obj", ""), "cannot read a surface");
}

// OFF variants: counts on the header line, per-vertex and per-face colours, comments.
TEST(ModelRead, OffVariants) {
  std::string text = "COFF 8 6 0 # counts on the header line\n";
  std::istringstream pts(kCubePoints);
  std::string line;
  while (std::getline(pts, line)) text += line + " 0.5 0.5 0.5 1\n";  // vertex colours
  for (const auto& f : kCubeFaces) text += f + " 255 0 0\n";        // face colours
  BRep b = funsheet::read_model(write("coff.off", text));
  EXPECT_EQ(b.surfaces.size(), 6u);
  EXPECT_EQ(b.vertices.size(), 8u);
  EXPECT_EQ(b.points[6].x, 1);
  EXPECT_EQ(b.points[6].z, 1);
}

// A polygon face of an OFF is one planar surface, and edge-adjacent coplanar polygons are
// merged: the cube with its top split into two rectangles still has 6 surfaces, and the
// points on the split (not where 3 surfaces meet) are not vertices. The splitting edge is
// inside a surface, so it is on no curve; the top's two boundary curves through the split
// points have 3 points each.
TEST(ModelRead, CoplanarNeighboursAreOneSurface) {
  std::string pts = std::string(kCubePoints) + "0.5 0 1\n0.5 1 1\n";  // 8, 9 on the top's edges
  auto faces = kCubeFaces;
  faces[1] = "4 4 8 9 7";
  faces.push_back("4 8 5 6 9");
  faces[2] = "5 0 1 5 8 4";  // front face now passes through 8
  faces[4] = "5 2 3 7 9 6";  // back face through 9
  BRep b = funsheet::read_model(write("split_top.off", off(pts, faces)));
  EXPECT_EQ(b.surfaces.size(), 6u);
  EXPECT_EQ(b.curves.size(), 12u);
  EXPECT_EQ(b.vertices.size(), 8u);
  EXPECT_EQ(b.vertex_at(8), -1);
  EXPECT_EQ(b.vertex_at(9), -1);
  int top = b.polygon_surface[1];
  EXPECT_EQ(b.polygon_surface[6], top);
  EXPECT_EQ(b.surfaces[top].polygons.size(), 2u);
  EXPECT_TRUE(b.surfaces[top].planar);
  EXPECT_NEAR(b.surfaces[top].normal.z, 1, 1e-12);
  int c = b.curve_between(4, 5);
  ASSERT_GE(c, 0);
  EXPECT_EQ(b.curves[c].points, (std::vector<funsheet::Index>{4, 8, 5}));
}

// Curve conventions: surfaces[0] is on the left walking points.front() -> back() from
// outside; ends are ordered by input index.
TEST(ModelRead, CurveSidesAndEnds) {
  BRep b = funsheet::read_model(write("cube2.off", off(kCubePoints, kCubeFaces)));
  // curve [0,1] (bottom front edge): walking 0 -> 1 seen from outside (from -y, z up), the
  // front face (polygon 2: 0 1 5 4, containing 0 -> 1) is on the left, the bottom on the right.
  int c = b.curve_between(0, 1);
  ASSERT_GE(c, 0);
  EXPECT_EQ(b.curves[c].points.front(), 0);
  EXPECT_EQ(b.curves[c].surfaces[0], b.polygon_surface[2]);
  EXPECT_EQ(b.curves[c].surfaces[1], b.polygon_surface[0]);
  EXPECT_NEAR(b.curves[c].dihedral_deg, 90, 1e-9);
  for (const auto& k : b.curves) {
    EXPECT_LT(b.vertices[k.vertices[0]].point, b.vertices[k.vertices[1]].point);
    EXPECT_EQ(b.vertices[k.vertices[0]].point, k.points.front());
    EXPECT_EQ(b.vertices[k.vertices[1]].point, k.points.back());
  }
  // each surface lists its 4 bounding curves
  for (const auto& s : b.surfaces) EXPECT_EQ(s.curves.size(), 4u);
}

// STL soups are welded; a triangle mesh is segmented by the feature angle: a box whose top
// is a shallow roof (two triangles at 10 degrees from each other) has 6 surfaces with a
// 30-degree feature angle and 7 with 5 degrees (or with coplanar segmentation).
TEST(ModelRead, FeatureAngleSegmentsTriangleMeshes) {
  double h = std::tan(5.0 * M_PI / 180) * 0.5;  // ridge along y at x = 0.5: each half tilts 5 deg
  std::vector<std::array<double, 3>> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1},
                                          {1, 1, 1}, {0, 1, 1}, {0.5, 0, 1 + h}, {0.5, 1, 1 + h}};
  // faces (outward): bottom, front (pentagon 0 1 5 8 4), right, back (2 3 7 9 6), left, roof
  std::vector<std::array<int, 3>> t = {{0, 3, 2}, {0, 2, 1}, {0, 1, 5}, {0, 5, 8}, {0, 8, 4},
                                       {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 9}, {2, 9, 6},
                                       {3, 0, 4}, {3, 4, 7}, {4, 8, 9}, {4, 9, 7}, {8, 5, 6}, {8, 6, 9}};
  std::ostringstream s;
  s << std::setprecision(17) << "solid roof\n";
  for (auto& tri : t) {
    s << " facet normal 0 0 0\n  outer loop\n";
    for (int v : tri) s << "   vertex " << p[v][0] << ' ' << p[v][1] << ' ' << p[v][2] << '\n';
    s << "  endloop\n endfacet\n";
  }
  s << "endsolid roof\n";
  std::string path = write("roof.stl", s.str());
  funsheet::ModelOptions wide;
  wide.feature_angle_deg = 30;
  BRep b = funsheet::read_model(path, wide);
  EXPECT_EQ(b.surfaces.size(), 6u);
  EXPECT_EQ(b.points.size(), 10u);  // 48 STL corners welded onto 10 points
  funsheet::ModelOptions narrow;
  narrow.feature_angle_deg = 5;  // the roof halves are 10 degrees apart
  EXPECT_EQ(funsheet::read_model(path, narrow).surfaces.size(), 7u);
  funsheet::ModelOptions planes;
  planes.segmentation = funsheet::ModelOptions::Segmentation::polygons;
  BRep c = funsheet::read_model(path, planes);
  EXPECT_EQ(c.surfaces.size(), 7u);
  int ridge = -1;
  for (std::size_t k = 0; k < c.curves.size(); ++k)  // (STL coordinates are floats)
    if (std::abs(c.curves[k].dihedral_deg - 170) < 1e-3) ridge = static_cast<int>(k);
  EXPECT_GE(ridge, 0) << "the ridge is a curve of dihedral 170";
}

// A curve need not have a vertex: a hexagonal prism (an STL) whose six side facets, 60
// degrees apart, form one curved surface under a 70-degree feature angle has 3 surfaces,
// 2 closed curves (the rims) and no vertex; with 30 degrees it is 8 planes, 18 curves, 12
// vertices.
TEST(ModelRead, ClosedCurvesWithoutVertices) {
  std::ostringstream s;
  s << std::setprecision(17) << "solid prism\n";
  auto P = [](int k, double z) {
    return std::array<double, 3>{std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), z};
  };
  auto tri = [&](std::array<double, 3> a, std::array<double, 3> b, std::array<double, 3> c) {
    s << " facet normal 0 0 0\n  outer loop\n";
    for (auto& p : {a, b, c}) s << "   vertex " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    s << "  endloop\n endfacet\n";
  };
  for (int k = 0; k < 6; ++k) {
    tri(P(k, 0), P(k + 1, 0), P(k + 1, 1));  // side quad k, counter-clockwise from outside
    tri(P(k, 0), P(k + 1, 1), P(k, 1));
    if (k > 0 && k < 5) {  // fans of the caps around corner 0
      tri(P(0, 1), P(k, 1), P(k + 1, 1));
      tri(P(0, 0), P(k + 1, 0), P(k, 0));
    }
  }
  s << "endsolid prism\n";
  std::string path = write("prism.stl", s.str());
  funsheet::ModelOptions smooth;
  smooth.feature_angle_deg = 70;
  BRep b = funsheet::read_model(path, smooth);
  EXPECT_EQ(b.surfaces.size(), 3u);
  EXPECT_EQ(b.curves.size(), 2u);
  EXPECT_TRUE(b.vertices.empty());
  int curved = 0;
  for (const auto& f : b.surfaces) curved += !f.planar;
  EXPECT_EQ(curved, 1);
  for (const auto& k : b.curves) {
    EXPECT_EQ(k.vertices[0], -1);
    EXPECT_EQ(k.points.size(), 7u);  // 6 rim points, the first repeated at the end
    EXPECT_EQ(k.points.front(), k.points.back());
    EXPECT_TRUE(k.convex);
    EXPECT_NEAR(k.dihedral_deg, 90, 1e-6);
  }
  funsheet::ModelOptions sharp;
  sharp.feature_angle_deg = 30;
  BRep c = funsheet::read_model(path, sharp);
  EXPECT_EQ(c.surfaces.size(), 8u);
  EXPECT_EQ(c.curves.size(), 18u);
  EXPECT_EQ(c.vertices.size(), 12u);
}

// OBJ through OpenMesh, with a continuation line.
TEST(ModelRead, ObjWithContinuationLines) {
  std::string obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                    "f 1 4 3 2\nf 5 6 \\\n7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  BRep b = funsheet::read_model(write("cont.obj", obj));
  EXPECT_EQ(b.surfaces.size(), 6u);
  EXPECT_EQ(b.vertices.size(), 8u);
}

// A tetrahedral mesh's boundary, surfaces separated by its feature segments (VTK cells of
// type 3): the unit cube as 6 tets around the diagonal 0-6 (Kuhn), features = its 12 edges.
TEST(ModelRead, TetMeshBoundaryWithFeatureSegments) {
  std::ostringstream s;
  s << "# vtk DataFile Version 2.0\ncube\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 double\n" << kCubePoints;
  std::vector<std::array<int, 4>> tets = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
  std::vector<std::array<int, 2>> edges = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  s << "CELLS " << tets.size() + edges.size() << ' ' << tets.size() * 5 + edges.size() * 3 << '\n';
  for (auto& t : tets) s << "4 " << t[0] << ' ' << t[1] << ' ' << t[2] << ' ' << t[3] << '\n';
  for (auto& e : edges) s << "2 " << e[0] << ' ' << e[1] << '\n';
  s << "CELL_TYPES " << tets.size() + edges.size() << '\n';
  for (std::size_t i = 0; i < tets.size(); ++i) s << "10\n";
  for (std::size_t i = 0; i < edges.size(); ++i) s << "3\n";
  BRep b = funsheet::read_model(write("kuhn.vtk", s.str()));
  EXPECT_EQ(b.polygons.size(), 12u);  // 2 boundary triangles per face
  EXPECT_EQ(b.surfaces.size(), 6u);
  EXPECT_EQ(b.curves.size(), 12u);
  EXPECT_EQ(b.vertices.size(), 8u);
}

}  // namespace

TEST(ModelRead, ObjFacesNameExistingVertices) {
  // Found by scripts/fuzz (fuzz_model): OpenMesh asserted on a face whose first vertex
  // reference is empty; faces are checked first, each vertex reference one line error.
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
  expect_refused(write("empty_ref.obj", v + "f /45/2 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n"),
                 "line 5: face refers to vertex '/45/2'");
  expect_refused(write("beyond.obj", v + "f 1 2 9\n"), "line 5: face refers to vertex '9' (4 vertices defined before it)");
  expect_refused(write("two.obj", v + "f 1 2\n"), "line 5: face with 2 vertices");
}
