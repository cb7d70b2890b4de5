// Every model in ../shared/external/models/ (SOURCES.md there): which read, which are
// refused, and why. Each expectation comes from the file's nature as SOURCES.md describes
// it (its counts were computed by an independent script: "N planar faces", "corner valence
// k:n", "chi"), or from the file's text (noted), never from this program's output.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>

#include "model/cad.hpp"
#include "model/read_model.hpp"

namespace fs = std::filesystem;
using funsheet::BRep;
using funsheet::Index;

namespace {

const fs::path kModels = fs::path(FUNSHEET_SHARED_DIR) / "external" / "models";

struct Case {
  std::string file;
  std::string refusal;  // empty: reads; else a substring of the error
  int surfaces = -1, vertices = -1, genus = -1;
  std::map<int, int> valences = {};  // valence -> number of vertices
  bool polygons = false;             // read with --segment polygons (planar polyhedra given as STL)
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.file; }

// chi = 2 - 2 genus.
const std::vector<Case> kCases = {
    // OFF (own parser)
    {"cgal/P.off", "", 15, 26, 1, {{3, 26}}},  // caps split into 6 polygons each: merged
    {"cgal/cube_quad.off", "", 6, 8, 0, {{3, 8}}},
    {"cinolib/pyramid.off", "", 5, 5, 0, {{3, 4}, {4, 1}}},  // base = 2 coplanar triangles
    {"geomview/cube.off", "", 6, 8, 0, {{3, 8}}},             // per-face colours
    {"geomview/dodec.off", "", 12, 20, 0, {{3, 20}}},
    {"geomview/octa.off", "", 8, 6, 0, {{4, 6}}},
    {"geomview/tetra.off", "", 4, 4, 0, {{3, 4}}},
    // the file's faces 0 "0 1 2 3" (z = 0) and 1 "4 5 6 7" (z = 1) are both counter-clockwise
    // seen from +z: bottom and top cannot both face outward
    {"geomview/unitcube.off", "inconsistently oriented"},
    // OBJ (OpenMesh), polygonal faces, continuation lines
    {"trimesh/box.obj", "", 6, 8, 0, {{3, 8}}},
    {"trimesh/wallhole.obj", "", 13, 17, 0, {{3, 12}, {4, 5}}},
    // STL (OpenMesh), triangle soups
    {"trimesh/unit_cube.STL", "", 6, 8, 0, {{3, 8}}},
    {"trimesh/large_block.STL", "", 6, 8, 0, {{3, 8}}},
    {"trimesh/7_8ths_cube.stl", "", 9, 14, 0, {{3, 14}}},
    {"trimesh/origin_inside.STL", "", 11, 16, 0, {{3, 16}}},
    {"trimesh/multibody.stl", "2 separate components"},       // "two bodies in one ASCII STL"
    {"trimesh/shared.STL", "non-manifold edge"},              // "two boxes sharing an edge"
    {"trimesh/angle_block.STL", "", -1, -1, 1},                // tessellated holes: chi = 0
    {"trimesh/featuretype.STL", "", -1, -1, 9},                // tessellated: chi = -16
    {"nightmare_of_polycubes/7-connected.stl", "", 14, 20, 0, {{3, 19}, {7, 1}}, true},
    {"nightmare_of_polycubes/8-connected.stl", "", 17, 25, 0, {{3, 24}, {8, 1}}, true},
    {"nightmare_of_polycubes/conjoined_twins.stl", "", 11, 17, 0, {{3, 16}, {4, 1}}, true},
    {"nightmare_of_polycubes/cuboid_tray_with_step.stl", "", 17, 25, 0, {{3, 22}, {4, 1}, {5, 2}}, true},
    {"nightmare_of_polycubes/cuboid_torus_with_step.stl", "", 16, 25, 1, {{3, 22}, {4, 1}, {5, 2}}, true},
    {"nightmare_of_polycubes/cuboid_screw_thread.stl", "", 38, 56, 0, {{3, 48}, {5, 8}}, true},
    {"nightmare_of_polycubes/24-connected.stl", "non-manifold vertex"},  // 8 boxes at one vertex
    // tetrahedral meshes: the boundary, surfaces between the tagged feature segments
    {"gmds_mambo_tets/cb0.vtk", "", 8, 12, 0, {{3, 12}}},
    {"gmds_mambo_tets/M1.vtk", "", 9, 14, 0, {{3, 14}}},
    {"gmds_mambo_tets/polycubeShape.vtk", "", 16, 28, 0, {{3, 28}}},
    {"gmds_mambo_tets/Cube.vtk", "", 6, 8, 0, {{3, 8}}},
    {"gmds_mambo_tets/B80.vtk", "", 6, 8, 0, {{3, 8}}},
    {"gmds_mambo_tets/B36.vtk", "", 28, 48, 0, {{3, 48}}},
    {"gmds_mambo_tets/B45.vtk", "", -1, 12, 0},                 // "12 corner pts" (curved faces)
    {"gmds_mambo_tets/quarter_crown.vtk", "", -1, 8, 0},        // "8 corner pts"
    {"robustpolycube/pente.mesh", "", 8, 12, 0, {{3, 12}}},     // Medit tets + feature edges
};

// For the gmds tet meshes: the corner points the file tags (VTK_VERTEX cells, type 1).
std::set<int> vtk_corner_points(const fs::path& p) {
  std::ifstream in(p);
  std::string tok;
  std::vector<std::vector<long>> cells;
  std::set<int> corners;
  while (in >> tok) {
    if (tok == "CELLS") {
      long n, size;
      in >> n >> size;
      cells.resize(n);
      for (auto& c : cells) {
        long k;
        in >> k;
        c.resize(k);
        for (auto& v : c) in >> v;
      }
    } else if (tok == "CELL_TYPES") {
      long n;
      in >> n;
      for (long c = 0; c < n; ++c) {
        int t;
        in >> t;
        if (t == 1) corners.insert(static_cast<int>(cells[c][0]));
      }
    }
  }
  return corners;
}

// CAD parts (model/cad.hpp). Those with a faceted twin of the same solid in the same folder
// (the nightmare_of_polycubes STEP and STL files) must have the twin's topology; the others
// are checked against the file itself: one solid, every CAD face in one surface, the kinds of
// surface the file's STEP entities name.
const std::map<std::string, std::string> kCadTwins = {
    {"nightmare_of_polycubes/7-connected.step", "nightmare_of_polycubes/7-connected.stl"},
    {"nightmare_of_polycubes/8-connected.step", "nightmare_of_polycubes/8-connected.stl"},
    {"nightmare_of_polycubes/conjoined_twins.step", "nightmare_of_polycubes/conjoined_twins.stl"},
    {"nightmare_of_polycubes/cuboid_tray_with_step.step", "nightmare_of_polycubes/cuboid_tray_with_step.stl"},
    {"nightmare_of_polycubes/cuboid_torus_with_step.step", "nightmare_of_polycubes/cuboid_torus_with_step.stl"},
    {"nightmare_of_polycubes/cuboid_screw_thread.step", "nightmare_of_polycubes/cuboid_screw_thread.stl"},
};
const std::set<std::string> kCadParts = {"gmsh/part.step", "gmsh/mambo_s34.step", "gmsh/t20_data.step",
                                         "pythonocc/face_recognition_sample_part.stp", "trimesh/featuretype.STEP"};

std::map<int, int> valence_histogram(const BRep& b) {
  std::map<int, int> h;
  for (const auto& v : b.vertices) ++h[v.valence()];
  return h;
}

TEST(ExternalCad, StepPartsHaveTheirFacetedTwinsTopology) {
  if (!fs::exists(kModels)) GTEST_SKIP() << kModels << " is absent";
  for (const auto& [step, stl] : kCadTwins) {
    BRep a = funsheet::read_model((kModels / step).string());
    funsheet::ModelOptions o;
    o.segmentation = funsheet::ModelOptions::Segmentation::polygons;
    BRep b = funsheet::read_model((kModels / stl).string(), o);
    EXPECT_EQ(a.surfaces.size(), b.surfaces.size()) << step;
    EXPECT_EQ(a.curves.size(), b.curves.size()) << step;
    EXPECT_EQ(valence_histogram(a), valence_histogram(b)) << step;
    EXPECT_EQ(a.genus, b.genus) << step;
    int concave_a = 0, concave_b = 0;
    for (const auto& k : a.curves) concave_a += !k.convex;
    for (const auto& k : b.curves) concave_b += !k.convex;
    EXPECT_EQ(concave_a, concave_b) << step;
  }
}

TEST(ExternalCad, StepPartsReadAsOneSolidWithTheFilesSurfaceKinds) {
  if (!fs::exists(kModels)) GTEST_SKIP() << kModels << " is absent";
  for (const std::string& rel : kCadParts) {
    const fs::path p = kModels / rel;
    BRep b = funsheet::read_model(p.string());
    ASSERT_TRUE(b.cad) << rel;
    // Every CAD face in exactly one surface.
    std::set<int> faces;
    size_t listed = 0;
    std::set<std::string> kinds;
    for (size_t s = 0; s < b.surfaces.size(); ++s) {
      for (int f : b.cad->surface_faces(static_cast<int>(s))) faces.insert(f), ++listed;
      for (const std::string& k : b.cad->surface_kinds(static_cast<int>(s))) kinds.insert(k);
    }
    EXPECT_EQ(faces.size(), listed) << rel << ": a face in two surfaces";
    // The surface kinds the file's entities name.
    std::ifstream in(p);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    const std::map<std::string, std::string> entity_kind = {{"PLANE(", "Plane"},
                                                            {"CYLINDRICAL_SURFACE", "Cylinder"},
                                                            {"TOROIDAL_SURFACE", "Torus"},
                                                            {"B_SPLINE_SURFACE", "BSpline surface"}};
    for (const auto& [entity, kind] : entity_kind) {
      if (text.find(entity) != std::string::npos) {
        EXPECT_TRUE(kinds.count(kind)) << rel << ": no " << kind;
      }
    }
    // The genus from the Euler characteristic of its triangles, counted here.
    std::set<std::pair<Index, Index>> edges;
    std::set<Index> used;
    for (const auto& t : b.polygons)
      for (size_t k = 0; k < t.size(); ++k) {
        edges.insert({std::min(t[k], t[(k + 1) % t.size()]), std::max(t[k], t[(k + 1) % t.size()])});
        used.insert(t[k]);
      }
    const long chi = static_cast<long>(used.size()) - static_cast<long>(edges.size()) + static_cast<long>(b.polygons.size());
    EXPECT_EQ(b.genus, (2 - chi) / 2) << rel;
    for (const auto& v : b.vertices) EXPECT_GE(v.valence(), 3) << rel;
  }
}

class External : public ::testing::TestWithParam<Case> {};

TEST_P(External, ReadsOrIsRefusedForItsReason) {
  const Case& k = GetParam();
  fs::path p = kModels / k.file;
  if (!fs::exists(p)) GTEST_SKIP() << p << " is absent";
  funsheet::ModelOptions o;
  if (k.polygons) o.segmentation = funsheet::ModelOptions::Segmentation::polygons;
  if (!k.refusal.empty()) {
    try {
      funsheet::read_model(p.string(), o);
      ADD_FAILURE() << k.file << " read; expected refusal: " << k.refusal;
    } catch (const funsheet::Error& e) {
      EXPECT_NE(std::string(e.what()).find(k.refusal), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
    }
    return;
  }
  BRep b = funsheet::read_model(p.string(), o);
  if (k.surfaces >= 0) {
    EXPECT_EQ(static_cast<int>(b.surfaces.size()), k.surfaces) << k.file;
  }
  if (k.vertices >= 0) {
    EXPECT_EQ(static_cast<int>(b.vertices.size()), k.vertices) << k.file;
  }
  if (k.genus >= 0) {
    EXPECT_EQ(b.genus, k.genus) << k.file;
  }
  if (!k.valences.empty()) {
    std::map<int, int> hist;
    for (const auto& v : b.vertices) ++hist[v.valence()];
    EXPECT_EQ(hist, k.valences) << k.file;
  }
  if (p.extension() == ".vtk") {
    std::set<int> got;
    for (const auto& v : b.vertices) got.insert(v.point);
    EXPECT_EQ(got, vtk_corner_points(p)) << "BRep vertices = the file's tagged corners";
  }
}

INSTANTIATE_TEST_SUITE_P(Models, External, ::testing::ValuesIn(kCases), [](const auto& info) {
  std::string n = info.param.file;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
});

// Every model file in the folder has a case above (a new file must be classified here).
TEST(External, EveryModelFileHasACase) {
  if (!fs::exists(kModels)) GTEST_SKIP() << kModels << " is absent";
  std::set<std::string> listed;
  for (const auto& k : kCases) listed.insert(k.file);
  for (const auto& d : fs::recursive_directory_iterator(kModels)) {
    if (!d.is_regular_file() || d.path().filename() == "SOURCES.md") continue;
    std::string rel = fs::relative(d.path(), kModels).string();
    std::string ext = d.path().extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const bool cad = ext == ".step" || ext == ".stp";  // the CAD cases below
    EXPECT_TRUE(cad ? kCadParts.count(rel) || kCadTwins.count(rel) : listed.count(rel)) << rel << " has no expectation";
  }
}

}  // namespace
