// Segmentation under --segment auto (docs/models.md, "Surfaces"): triangle-only OBJ and PLY
// are grouped by the feature angle, as STL is; OFF and files with polygons of more than three
// vertices (quads, n-gons, mixed with triangles) by coplanarity. The model: a prism on a
// regular 24-gon, its side facets 15 degrees apart, so one curved side and two caps under a
// 30-degree feature angle, and 24 + 2 planes by coplanarity.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <vector>

#include "model/read_model.hpp"

namespace fs = std::filesystem;
using funsheet::BRep;
using funsheet::ModelOptions;

namespace {

constexpr int kSides = 24;

struct Soup {
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<int>> faces;
};

/// The prism: bottom ring 0..23 (z = 0), top ring 24..47 (z = 1), radius 1, outward faces.
/// Its sides are quads or two triangles each, its caps fans of triangles around corner 0.
Soup prism(bool quad_sides) {
  Soup s;
  for (double z : {0.0, 1.0})
    for (int k = 0; k < kSides; ++k)
      s.points.push_back({std::cos(2 * M_PI * k / kSides), std::sin(2 * M_PI * k / kSides), z});
  auto b = [](int k) { return k % kSides; };
  auto t = [](int k) { return kSides + k % kSides; };
  for (int k = 0; k < kSides; ++k) {
    if (quad_sides) {
      s.faces.push_back({b(k), b(k + 1), t(k + 1), t(k)});
    } else {
      s.faces.push_back({b(k), b(k + 1), t(k + 1)});
      s.faces.push_back({b(k), t(k + 1), t(k)});
    }
  }
  for (int k = 1; k + 1 < kSides; ++k) {
    s.faces.push_back({b(0), b(k + 1), b(k)});
    s.faces.push_back({t(0), t(k), t(k + 1)});
  }
  return s;
}

std::string obj(const Soup& s) {
  std::ostringstream o;
  o << std::setprecision(17);
  for (const auto& p : s.points) o << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for (const auto& f : s.faces) {
    o << 'f';
    for (int v : f) o << ' ' << v + 1;
    o << '\n';
  }
  return o.str();
}

/// The points, one a line, then the faces as "n v0 v1 ...", as PLY and OFF write them.
void points_and_faces(std::ostringstream& o, const Soup& s) {
  for (const auto& p : s.points) o << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for (const auto& f : s.faces) {
    o << f.size();
    for (int v : f) o << ' ' << v;
    o << '\n';
  }
}

std::string ply(const Soup& s) {
  std::ostringstream o;
  o << std::setprecision(17) << "ply\nformat ascii 1.0\nelement vertex " << s.points.size()
    << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << s.faces.size()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  points_and_faces(o, s);
  return o.str();
}

std::string off(const Soup& s) {
  std::ostringstream o;
  o << std::setprecision(17) << "OFF\n" << s.points.size() << ' ' << s.faces.size() << " 0\n";
  points_and_faces(o, s);
  return o.str();
}

std::string write(const std::string& name, const std::string& text) {
  fs::path d = fs::temp_directory_path() / ("funsheet_model_segment_" + std::to_string(::getpid()));
  fs::create_directories(d);
  fs::path p = d / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

ModelOptions segmented(ModelOptions::Segmentation s) {
  ModelOptions o;
  o.segmentation = s;
  return o;
}

int curved_surfaces(const BRep& b) {
  int n = 0;
  for (const auto& s : b.surfaces) n += !s.planar;
  return n;
}

}  // namespace

TEST(ModelSegment, TriangleObjAndPlyAreSegmentedByTheFeatureAngle) {
  const Soup tris = prism(false);
  for (const std::string& path : {write("prism.obj", obj(tris)), write("prism.ply", ply(tris))}) {
    BRep b = funsheet::read_model(path);
    EXPECT_EQ(b.polygons.size(), 2u * kSides + 2u * (kSides - 2)) << path;
    EXPECT_EQ(b.surfaces.size(), 3u) << path;  // the curved side and the two caps
    EXPECT_EQ(curved_surfaces(b), 1) << path;
    EXPECT_EQ(b.curves.size(), 2u) << path;  // the two rims, closed
    EXPECT_TRUE(b.vertices.empty()) << path;
    EXPECT_EQ(funsheet::read_model(path, segmented(ModelOptions::Segmentation::polygons)).surfaces.size(),
              kSides + 2u)
        << path;
    ModelOptions narrow;
    narrow.feature_angle_deg = 10;  // below the 15 degrees between side facets
    EXPECT_EQ(funsheet::read_model(path, narrow).surfaces.size(), kSides + 2u) << path;
  }
}

// A mesh with one polygon of more than three vertices keeps its faces: quad sides with
// triangle caps (a mixed mesh) are 24 + 2 surfaces under auto, 3 under feature-angle. OFF,
// funsheet's own format, is segmented as polygons even when it is all triangles.
TEST(ModelSegment, PolygonMixedAndOffMeshesAreSegmentedAsPolygons) {
  const std::string mixed = write("prism_quads.obj", obj(prism(true)));
  EXPECT_EQ(funsheet::read_model(mixed).surfaces.size(), kSides + 2u);
  EXPECT_EQ(funsheet::read_model(mixed, segmented(ModelOptions::Segmentation::feature_angle)).surfaces.size(), 3u);
  const std::string tri_off = write("prism.off", off(prism(false)));
  EXPECT_EQ(funsheet::read_model(tri_off).surfaces.size(), kSides + 2u);
  EXPECT_EQ(funsheet::read_model(tri_off, segmented(ModelOptions::Segmentation::feature_angle)).surfaces.size(), 3u);
}
