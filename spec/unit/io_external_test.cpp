// Every hex mesh file under ../shared/external/hex/ (.vtk and .mesh) reads, and its hex and
// node counts match an independent, deliberately dumb count of the file's text (a different
// parser: std::istringstream over lines). The tagged tet models read as tet meshes with
// surface tags that match the models' planar faces. Skipped when ../shared is absent.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "io/mesh_io.hpp"
#include "unit/io_test_util.hpp"

using namespace funsheet;
namespace fs = std::filesystem;

namespace {

const fs::path kExternal = fs::path(FUNSHEET_SHARED_DIR) / "external";

struct DumbCount {
  long nodes = 0, hexes = 0;
  bool other_volume_cells = false;  // cells of 4 to 6 nodes in a VTK volume file
};

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}
bool alpha(const std::string& s) { return !s.empty() && std::isalpha(static_cast<unsigned char>(s[0])); }

/// Medit: the number of lines of 4 numbers after "Vertices" (and its count line), and of
/// 9 numbers after "Hexahedra". VTK: the numbers between POINTS and CELLS over 3, and the
/// lines of the CELLS block starting with 8.
DumbCount dumb_count(const fs::path& p) {
  std::ifstream in(p);
  DumbCount c;
  std::string line, block;
  bool medit = p.extension() == ".mesh";
  while (std::getline(in, line)) {
    std::vector<std::string> w = words(line);
    if (w.empty()) continue;
    if (alpha(w[0])) {
      block = w[0];
      continue;
    }
    if (medit) {
      if (block == "Vertices" && w.size() == 4) ++c.nodes;
      if (block == "Hexahedra" && w.size() == 9) ++c.hexes;
    } else {
      if (block == "POINTS") c.nodes += static_cast<long>(w.size());
      if (block == "CELLS") {
        if (w[0] == "8") ++c.hexes;
        if (w[0] == "4" || w[0] == "5" || w[0] == "6") c.other_volume_cells = true;
      }
    }
  }
  if (!medit) c.nodes /= 3;
  return c;
}

}  // namespace

TEST(IoExternal, EveryHexMeshFileReads) {
  const fs::path dir = kExternal / "hex";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " absent: no external test data";
  int files = 0, rejected = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const fs::path& p = e.path();
    if (p.extension() != ".vtk" && p.extension() != ".mesh") continue;
    SCOPED_TRACE(p.string());
    ++files;
    DumbCount dumb = dumb_count(p);
    if (dumb.other_volume_cells) {
      // Mixed cells (gmds several_types.vtk: a tet, a pyramid, a voxel and a hex): rejected,
      // naming the file and the other cell types.
      std::string msg = test::error_of([&] { io::read_hex_mesh(p.string()); });
      EXPECT_NE(msg.find(p.string()), std::string::npos) << msg;
      EXPECT_NE(msg.find("not a hexahedral mesh"), std::string::npos) << msg;
      ++rejected;
      continue;
    }
    io::Warnings w;
    HexMesh m;
    ASSERT_NO_THROW(m = io::read_hex_mesh(p.string(), &w));
    EXPECT_EQ(m.num_hexes(), dumb.hexes);
    EXPECT_EQ(m.num_nodes(), dumb.nodes);
    EXPECT_GT(m.num_hexes(), 0);
  }
  EXPECT_GE(files, 50);  // SOURCES.md lists 56 .vtk/.mesh hex files
  EXPECT_EQ(rejected, 1);
}

TEST(IoExternal, QuirkFilesGiveTheirWarnings) {
  const fs::path dir = kExternal / "hex" / "hexalab";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " absent: no external test data";
  io::Warnings w;
  // 8-node cells typed VTK_TETRA: read as hexahedra, warned.
  io::read_hex_mesh((dir / "2019_symmetric_moving_frames" / "hex_cube_coarse.vtk").string(), &w);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("typed VTK_TETRA (10) have 8 nodes"), std::string::npos) << w[0];
  // Quadrilaterals listing interior faces too: skipped (reported), harmless.
  w.clear();
  io::read_hex_mesh((dir / "2019_selective_padding" / "Gear.mesh").string(), &w);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("Quadrilaterals: 27780"), std::string::npos) << w[0];
}

TEST(IoExternal, TaggedTetModelsReadWithSurfaceTagsOnPlanarFaces) {
  const fs::path dir = kExternal / "models" / "gmds_mambo_tets";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " absent: no external test data";
  for (const char* name : {"Cube.vtk", "cb0.vtk", "M1.vtk", "polycubeShape.vtk"}) {
    SCOPED_TRACE(name);
    const std::string path = (dir / name).string();
    // Dumb count of the CELL_TYPES block: tets are type 10, boundary triangles type 5.
    std::ifstream in(path);
    std::string line, block;
    long tets = 0, tris = 0;
    while (std::getline(in, line)) {
      auto w = words(line);
      if (w.empty()) continue;
      if (alpha(w[0])) { block = w[0]; continue; }
      if (block == "CELL_TYPES")
        for (auto& t : w) { tets += t == "10"; tris += t == "5"; }
    }
    io::Warnings warnings;
    TetMesh m = io::read_tet_mesh(path, &warnings);
    EXPECT_EQ(static_cast<long>(m.tets.size()), tets);
    EXPECT_EQ(static_cast<long>(m.tagged_triangles.size()), tris);
    // These models are polyhedra whose faces lie on pairwise distinct planes; the inferred
    // tags must be exactly the faces: each tag's triangles on one plane, and no two tags on
    // the same plane.
    std::map<int, std::pair<Vec3, double>> plane;  // tag -> (unit normal, offset)
    for (size_t i = 0; i < m.tagged_triangles.size(); ++i) {
      const auto& t = m.tagged_triangles[i];
      Vec3 a = m.nodes[t[0]], b = m.nodes[t[1]], c = m.nodes[t[2]];
      Vec3 n = normalized(cross(b - a, c - a));
      auto [it, fresh] = plane.try_emplace(m.triangle_tags[i], n, dot(n, a));
      const auto& [n0, d0] = it->second;
      for (const Vec3& p : {a, b, c}) EXPECT_NEAR(dot(n0, p), d0, 1e-6) << "tag " << m.triangle_tags[i];
      EXPECT_NEAR(std::abs(dot(n0, n)), 1.0, 1e-6) << "tag " << m.triangle_tags[i];
    }
    for (auto i = plane.begin(); i != plane.end(); ++i)
      for (auto j = std::next(i); j != plane.end(); ++j) {
        double c = dot(i->second.first, j->second.first);
        bool same = std::abs(std::abs(c) - 1) < 1e-6 && std::abs(i->second.second - (c > 0 ? 1 : -1) * j->second.second) < 1e-6;
        EXPECT_FALSE(same) << "tags " << i->first << " and " << j->first << " on one plane";
      }
    EXPECT_GE(plane.size(), 6u);
  }
}
