// Real data: the checker over every hex mesh in ../shared/external/hex/ (skipped when the
// folder is absent). Counts are derived independently in the test, by construction:
// - ogrid.vtk is a pillowed cube (SOURCES.md says "inner cube + 6 surrounding hexes"): we
//   build the padded unit cube ourselves and compare its dual and its verdict;
// - unit.vtk is one hex: Fig. 1's counts (3 sheets, 3 chords);
// - every small mesh is refined by 2 in the test (refine2) and the refined counts follow
//   from the original's: the chord along axis a of a hex becomes 4 sub-columns, which stay
//   4 distinct chords when the chord is open (reaches the boundary: a 4-fold cover of a path
//   is 4 paths) and 1, 2 or 4 when it is closed (a cycle: the cover's monodromy); each sheet
//   becomes the 2 sub-layers on its two sides, distinct when the sheet is two-sided - always
//   so for a sheet without self-intersection in a domain whose boundary is one sphere (a
//   ball: every properly embedded surface is two-sided), otherwise 1 or 2;
// - capture (Def. 9) of every surface is computed here from the mesh alone (sheets as classes
//   of parallel edges, Def. 3, by a union-find of this file) and compared with the checker's.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <numeric>
#include <set>

#include "checker_support.hpp"
#include "io/mesh_io.hpp"
#include "mesh/validity.hpp"

using namespace funsheet;
using namespace funsheet::test;
namespace fs = std::filesystem;

namespace {

fs::path hex_dir() { return fs::path(FUNSHEET_SHARED_DIR) / "external" / "hex"; }

std::vector<fs::path> hex_files() {
  std::vector<fs::path> out;
  if (!fs::exists(hex_dir())) return out;
  for (const auto& e : fs::recursive_directory_iterator(hex_dir())) {
    auto ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".vtk" || ext == ".mesh" || ext == ".msh")) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct Counts {
  Index sheets = 0, chords = 0, open_chords = 0, self_intersecting = 0, hexes = 0, boundary = 0;
  long euler = 0;  // of the boundary quad surface
};

Counts counts(const HexMesh& m) {
  Topology t = build_topology(m);
  Sheets s = primal_sheets(m, t);
  Chords c = primal_chords(m, t, s);
  Counts k;
  k.sheets = s.count();
  k.chords = c.count();
  k.hexes = m.num_hexes();
  k.boundary = static_cast<Index>(t.boundary_faces.size());
  std::vector<char> open(c.count(), 0);
  for (Index f : t.boundary_faces) open[c.face_chord[f]] = 1;
  for (char o : open) k.open_chords += o;
  for (char x : s.self_intersecting) k.self_intersecting += x;
  long bv = 0, be = 0;
  for (char x : t.is_boundary_node) bv += x;
  for (char x : t.is_boundary_edge) be += x;
  k.euler = bv - be + static_cast<long>(t.boundary_faces.size());
  return k;
}

/// Sheets computed here (Def. 3), independently of primal_sheets: the edges of one parallel
/// group of a hex (ref::kEdges, group g = edges along local axis g) are in one sheet, closed
/// transitively over the hexes (a union-find over edges keyed by their sorted node pair).
struct OwnSheets {
  std::vector<std::array<Index, 3>> of;  // of[h][g]: class of hex h's group-g edges
  int multiplicity(Index h, Index c) const { return (of[h][0] == c) + (of[h][1] == c) + (of[h][2] == c); }
  /// The hexes of class c, ascending.
  std::vector<Index> hexes(Index c) const {
    std::vector<Index> v;
    for (Index h = 0; h < static_cast<Index>(of.size()); ++h)
      if (multiplicity(h, c) > 0) v.push_back(h);
    return v;
  }
};

OwnSheets own_sheets(const HexMesh& m) {
  std::map<std::pair<Index, Index>, Index> id;
  std::vector<Index> parent;
  auto edge = [&](Index a, Index b) {
    auto [it, fresh] = id.try_emplace({std::min(a, b), std::max(a, b)}, static_cast<Index>(parent.size()));
    if (fresh) parent.push_back(it->second);
    return it->second;
  };
  auto find = [&](Index x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<std::array<Index, 3>> first(m.hexes.size());
  for (Index h = 0; h < m.num_hexes(); ++h)
    for (int g = 0; g < 3; ++g) {
      const auto& E = ref::kEdges;
      first[h][g] = edge(m.hexes[h][E[4 * g][0]], m.hexes[h][E[4 * g][1]]);
      for (int k = 1; k < 4; ++k)
        parent[find(edge(m.hexes[h][E[4 * g + k][0]], m.hexes[h][E[4 * g + k][1]]))] = find(first[h][g]);
    }
  OwnSheets s;
  s.of.resize(m.hexes.size());
  for (Index h = 0; h < m.num_hexes(); ++h)
    for (int g = 0; g < 3; ++g) s.of[h][g] = find(first[h][g]);
  return s;
}

/// Def. 9 for surface s, from the mesh and the surface's faces only: H_s (the hexes with a
/// face on s) lies in one sheet, each hex once, through the edge group transversal to its
/// face on s (the group along the face's normal axis). `transversal` gets the distinct
/// sheets through the faces' hexes that way; s is captured when it is one sheet and every
/// hex of H_s is in it once.
struct OwnCapture {
  std::set<Index> transversal;
  bool captures = false;
  Index hexes = 0;  // |H_s|
};

OwnCapture own_capture(const Topology& t, const OwnSheets& S, const std::vector<int>& face_surface, int s) {
  OwnCapture c;
  std::set<Index> hs;
  for (Index f : t.boundary_faces) {
    if (face_surface[f] != s) continue;
    const HexFace q = t.face_hexes[f][0];
    c.transversal.insert(S.of[q.hex][ref::face_axis(q.local)]);
    hs.insert(q.hex);
  }
  c.hexes = static_cast<Index>(hs.size());
  if (c.transversal.size() != 1) return c;
  const Index P = *c.transversal.begin();
  c.captures = true;
  for (Index h : hs) c.captures = c.captures && S.multiplicity(h, P) == 1;
  return c;
}

bool combinatorially_valid(const HexMesh& m) {
  Topology t = build_topology(m);
  for (const auto& d : validate(m, t))
    if (is_combinatorial(d.problem)) return false;
  return true;
}

}  // namespace

TEST(RealData, CheckRunsOnEveryMeshAndRefinementPredictsCounts) {
  auto files = hex_files();
  if (files.empty()) GTEST_SKIP() << "no external hex meshes at " << hex_dir() << " (absent)";
  int checked = 0, refined = 0, rejected = 0, surfaces = 0, captured = 0;
  for (const fs::path& p : files) {
    SCOPED_TRACE(p.string());
    HexMesh m;
    try {
      m = io::read_hex_mesh(p.string());
    } catch (const Error& e) {
      ++rejected;  // negative samples (mixed cells, ...) are rejected with a message
      EXPECT_NE(std::string(e.what()).find(p.filename().string()), std::string::npos) << e.what();
      continue;
    }
    if (m.hexes.empty() || !combinatorially_valid(m)) {
      ++rejected;
      continue;
    }
    // The check itself (what `funsheet check` runs) completes; its capture of every surface
    // (Def. 9) is the one computed here from the mesh alone, and a captured surface is listed
    // among its capturing sheet's levels.
    auto c = check_inferred(m);
    ++checked;
    const auto& L = c->report.levels;
    const OwnSheets own = own_sheets(c->mesh);
    for (int s = 0; s < c->assoc.num_surfaces; ++s) {
      SCOPED_TRACE("surface " + std::to_string(s));
      const OwnCapture mine = own_capture(c->topo, own, c->assoc.face_surface, s);
      const Capture& k = L.surfaces[s];
      EXPECT_EQ(k.captures, mine.captures) << k.reason();
      EXPECT_EQ(k.hexes, mine.hexes);
      // The checker's transversal sheets are the ones found here (compared as hex sets).
      std::set<std::vector<Index>> theirs, ours;
      for (Index P : transversal_sheets(*c->g, s)) theirs.insert(c->sheet_hexes(P));
      for (Index P : mine.transversal) ours.insert(own.hexes(P));
      EXPECT_EQ(theirs, ours);
      captured += mine.captures;
      ++surfaces;
      if (!k.captures) continue;
      EXPECT_EQ(c->sheet_hexes(k.sheet), own.hexes(*mine.transversal.begin()));
      const auto& lv = L.sheets[k.sheet];
      bool listed = std::count(lv.level1.begin(), lv.level1.end(), s) + std::count(lv.level2.begin(), lv.level2.end(), s);
      EXPECT_TRUE(listed);
    }
    if (m.num_hexes() > 2000) continue;  // keep the suite fast
    Counts a = counts(m), b = counts(refine2(m));
    ++refined;
    EXPECT_EQ(b.hexes, 8 * a.hexes);
    EXPECT_EQ(b.boundary, 4 * a.boundary);
    EXPECT_EQ(b.open_chords, 4 * a.open_chords);
    Index closed = a.chords - a.open_chords;
    EXPECT_GE(b.chords - b.open_chords, closed);
    EXPECT_LE(b.chords - b.open_chords, 4 * closed);
    EXPECT_GE(b.sheets, a.sheets);
    EXPECT_LE(b.sheets, 2 * a.sheets);
    if (a.euler == 2 && a.self_intersecting == 0) EXPECT_EQ(b.sheets, 2 * a.sheets);
    std::cout << "[real data] " << p.lexically_relative(hex_dir()).string() << ": " << a.hexes
              << " hexes, " << a.sheets << " sheets -> " << b.sheets << ", " << a.chords
              << " chords -> " << b.chords << ", fundamental " << c->report.fundamental << "\n";
  }
  std::cout << "[real data] checked " << checked << ", refined " << refined << ", rejected "
            << rejected << " of " << files.size() << " files; " << captured << " of " << surfaces
            << " surfaces captured\n";
  EXPECT_GT(checked, 10);
  // Both outcomes of the capture comparison occur on the real meshes.
  EXPECT_GT(captured, 0);
  EXPECT_LT(captured, surfaces);
}

// ogrid.vtk (gmds): an O-grid = the padded unit cube. Built here: core + 6 pads; 4 sheets
// (3 through the core, extended, + the pad) and 6 chords (3 radial through the core + 3
// rings in the pad: nx+ny+nz+1 and nx ny+ny nz+nz nx+nx+ny+nz for 1x1x1). Its 6 surfaces
// are captured by the pad (level 1) and it is fundamental, as the built one.
TEST(RealData, OgridIsThePaddedCube) {
  fs::path p = hex_dir() / "gmds" / "ogrid.vtk";
  if (!fs::exists(p)) GTEST_SKIP() << p << " absent";
  auto file = check_inferred(io::read_hex_mesh(p.string()));
  auto built = check_inferred(pad_boundary(box_grid(1, 1, 1)));
  EXPECT_EQ(built->sheets.count(), 4);
  EXPECT_EQ(built->chords.count(), 6);
  EXPECT_EQ(file->mesh.num_hexes(), built->mesh.num_hexes());
  EXPECT_EQ(file->sheets.count(), built->sheets.count());
  EXPECT_EQ(file->chords.count(), built->chords.count());
  EXPECT_EQ(file->assoc.num_surfaces, 6);
  EXPECT_EQ(file->report.fundamental, built->report.fundamental);
  EXPECT_TRUE(file->report.fundamental);
  int level1 = 0;
  for (const auto& s : file->report.levels.sheets) level1 += !s.level1.empty();
  EXPECT_EQ(level1, 1);
}

// unit.vtk (planarhexmeshes): one hex, Fig. 1: 3 sheets, 3 chords, fundamental with each
// sheet level 1 for two opposite faces.
TEST(RealData, UnitHexIsFig1) {
  fs::path p = hex_dir() / "planarhexmeshes" / "unit.vtk";
  if (!fs::exists(p)) GTEST_SKIP() << p << " absent";
  auto c = check_inferred(io::read_hex_mesh(p.string()));
  EXPECT_EQ(c->mesh.num_hexes(), 1);
  EXPECT_EQ(c->sheets.count(), 3);
  EXPECT_EQ(c->chords.count(), 3);
  EXPECT_TRUE(c->report.fundamental);
}
