// Properties of the definition checkers (Defs. 3-14) on generated meshes. Cases are tagged
// (mesh generator, outcome) and the shares named are checked (coverage.hpp).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "coverage.hpp"

#include "checker_support.hpp"
#include "generators.hpp"

using namespace funsheet;

namespace {
std::unique_ptr<test::Checked> labelled(const gen::LabelledMesh& m) {
  return test::check_labelled(m.mesh, m.labels);
}
Index open_chords(const HexMesh& m) {
  Topology t = build_topology(m);
  Sheets s = primal_sheets(m, t);
  Chords c = primal_chords(m, t, s);
  std::vector<char> open(c.count(), 0);
  for (Index f : t.boundary_faces) open[c.face_chord[f]] = 1;
  return static_cast<Index>(std::count(open.begin(), open.end(), 1));
}
}  // namespace

// Def. 9: at most one sheet captures a surface, and it is capturing_sheet's candidate
// (brute force over every sheet).
FUNSHEET_PROP(FundamentalProps, AtMostOneSheetCapturesASurface,
              {.min_shares = test::Shares{{{"a surface captured"}, 0.30}, {{"a surface not captured"}, 0.10}} +
                             gen::every_mesh(0.04)}) {
  auto m = *gen::any_mesh();
  auto c = labelled(m);
  RC_TAG(gen::mesh_kind(m));
  bool some = false, not_all = false;
  for (int s = 0; s < c->assoc.num_surfaces; ++s) (c->report.levels.surfaces[s].captures ? some : not_all) = true;
  if (some) RC_TAG("a surface captured");
  if (not_all) RC_TAG("a surface not captured");
  for (int s = 0; s < c->assoc.num_surfaces; ++s) {
    int n = 0;
    Index who = kNone;
    for (Index P = 0; P < c->sheets.count(); ++P)
      if (captures(*c->g, P, s).captures) ++n, who = P;
    RC_ASSERT(n <= 1);
    Capture k = capturing_sheet(*c->g, s);
    RC_ASSERT(k.captures == (n == 1));
    if (n == 1) RC_ASSERT(k.sheet == who);
  }
}

// Box grids (interior jitter, labels per side): fundamental; each side is captured by the
// layer of hexes along it, which is exactly H_s; the inferred association finds the same
// 6 surfaces as the labels.
FUNSHEET_PROP(FundamentalProps, BoxGridsAreFundamental, {.min_shares = {{{"grid: 2+ hexes"}, 0.80}}}) {
  auto m = *gen::box_grid();
  RC_TAG(m.mesh.num_hexes() == 1 ? "grid: 1 hex" : "grid: 2+ hexes");
  auto c = labelled(m);
  RC_ASSERT(c->assoc.num_surfaces == 6);
  RC_ASSERT(c->report.fundamental);
  for (int s = 0; s < 6; ++s) {
    const Capture& k = c->report.levels.surfaces[s];
    RC_ASSERT(static_cast<Index>(c->sheets.sheet_hexes[k.sheet].size()) == k.hexes);
  }
  RC_ASSERT(test::check_inferred(m.mesh)->assoc.num_surfaces == 6);
}

// Padding the whole boundary of a box or polycube: one new sheet, level 1 for every
// surface, and the mesh is fundamental (every curve then has two fundamental chords in the
// pad ring, each the crossing of the pad with a level 3 layer).
FUNSHEET_PROP(FundamentalProps, PaddedMeshesAreFundamental,
              {.min_shares = {{{"mesh: box_grid"}, 0.25}, {{"mesh: voxel_grid"}, 0.25}}}) {
  auto m = gen::coin() ? *gen::box_grid() : *gen::voxel_grid();
  RC_TAG(gen::mesh_kind(m));
  auto before = test::check_inferred(m.mesh);
  auto c = test::check_inferred(test::pad_boundary(m.mesh, 0.1));
  RC_ASSERT(c->sheets.count() == before->sheets.count() + 1);
  RC_ASSERT(c->report.fundamental);
  Index pad = c->sheets.hex_sheet[m.mesh.num_hexes()][2];
  RC_ASSERT(static_cast<int>(c->report.levels.sheets[pad].level1.size()) == c->assoc.num_surfaces);
}

// Uniform refinement by 2 (ball-like domains, no self-intersecting sheet): twice the sheets,
// four times the open chords (see spec/real_data_test.cpp for the derivation).
// (Meshes with a self-intersecting sheet are not drawn: self_crossing; doublets' sheets touch
// themselves but are two-sided.)
FUNSHEET_PROP(FundamentalProps, RefinementDoublesSheets,
              {.min_shares = {{{"mesh: box_grid"}, 0.10}, {{"mesh: voxel_grid"}, 0.10},
                              {{"mesh: thex"}, 0.10}, {{"mesh: doublets"}, 0.10}}}) {
  const int which = gen::uniform(0, 4);
  auto m = which == 0 ? *gen::box_grid() : which == 1 ? *gen::voxel_grid() : which == 2 ? *gen::thex_mesh() : *gen::doublets();
  RC_TAG(gen::mesh_kind(m));
  Topology t = build_topology(m.mesh);
  Sheets s = primal_sheets(m.mesh, t);
  RC_PRE(std::count(s.self_intersecting.begin(), s.self_intersecting.end(), 1) == 0);
  HexMesh r = test::refine2(m.mesh);
  Topology tr = build_topology(r);
  RC_ASSERT(primal_sheets(r, tr).count() == 2 * s.count());
  RC_ASSERT(open_chords(r) == 4 * open_chords(m.mesh));
}
