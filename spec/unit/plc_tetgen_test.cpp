// TetGen on the generator's PLC: the retry on a rotated PLC when TetGen 1.5.0 crashes
// and the rerun without facet merging when TetGen lists stale facet triangles
// and TetGen stopped after a time limit
// (ops/tetgen.hpp, TetgenOptions::retry_rotated, retry_unmerged, time_limit_s).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <set>

#include "classify/classify.hpp"
#include "generate/generate.hpp"
#include "generate/plc.hpp"
#include "mesh/bbox.hpp"
#include "model/read_model.hpp"
#include "ops/tetgen.hpp"

using namespace funsheet;

namespace {
/// TetGen's input for the generator's PLC, facet markers shifted by `shift` (the generator
/// shifts by 1: TetGen's 0 is "no marker").
funsheet::Plc tetgen_input(const generate::Plc& g, int shift = 1) {
  funsheet::Plc in;
  in.points = g.points;
  for (const auto& t : g.triangles) in.facets.push_back({t[0], t[1], t[2]});
  for (int m : g.markers) in.facet_markers.push_back(m + shift);
  return in;
}
}  // namespace
TEST(PlcTetgen, ACrashOfTetgenIsRetriedOnARotatedPlc) {
  // A unit cube turned by a random rotation (a case the rigid-motion property found): the
  // faces are planar only up to rounding, and TetGen 1.5.0 asserts (finddirection:
  // `nonconvex') on its PLC. Turned by a fixed rotation it goes through; the tet mesh keeps
  // the PLC's points exactly (the first ones, in order).
  const std::vector<Vec3> P{{1.341, 3.246, 0.80300000000000005},
                            {1.7950901410730566, 2.9060816292020175, -0.020563989605116628},
                            {0.90823725945721301, 2.6450268239522936, -0.40180191403775101},
                            {0.45414711838415633, 2.9849451947502761, 0.42176207556736567},
                            {1.2555944372424959, 4.1494964802643528, 0.38300000000000012},
                            {1.7096845783155525, 3.8095781094663703, -0.44056398960511645},
                            {0.82283169669970879, 3.5485233042166464, -0.82180191403775094},
                            {0.36874155562665212, 3.8884416750146289, 0.0017620755673657396}};
  const std::vector<std::vector<Index>> F{{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                          {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  BRep b = build_brep(P, F, "rotated cube");
  generate::Plc g = generate::build_plc(b, {});
  funsheet::Plc in = tetgen_input(g, 0);
  TetgenOptions once{"Y"};
  once.retry_rotated = false;
  try {
    tetrahedralize_plc(in, once);
    GTEST_SKIP() << "TetGen no longer crashes on this PLC: the retry is not exercised here";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("TetGen crashed"), std::string::npos) << e.what();
  }
  TetMesh m = tetrahedralize_plc(in, TetgenOptions{"Y"});
  ASSERT_GE(m.nodes.size(), in.points.size());
  for (size_t i = 0; i < in.points.size(); ++i) EXPECT_EQ(m.nodes[i], in.points[i]) << i;
  double vol = 0;
  for (const auto& T : m.tets)
    vol += dot(m.nodes[T[1]] - m.nodes[T[0]], cross(m.nodes[T[2]] - m.nodes[T[0]], m.nodes[T[3]] - m.nodes[T[0]])) / 6;
  EXPECT_NEAR(std::abs(vol), 1.0, 1e-9);
}

TEST(PlcTetgen, StaleFacetTrianglesAreRedoneWithoutMerging) {
  // nonsweepable.off under scripts/measure-robustness's rigid motion seed 14 (a case the
  // rigid-motion property found), derived table, volume bound bbox/20. The cut facets are
  // planar only up to rounding; TetGen 1.5.0 merges the coplanar triangles of a cut and its
  // sliver splitting then puts a point into a merged edge without updating the facet: it
  // lists triangles on a cut that are not faces of its tetrahedra (THex would leave their
  // quads unlabelled and step 4 refused a level 2 pillow as interior_free_border). The
  // wrapper detects it and runs TetGen again with -M (TetgenOptions::retry_unmerged).
  const std::vector<Vec3> P{
      {8.807047791322358, -4.577695468793537, -4.884489731339217},
      {10.918016021987661, -2.7718090861244797, -3.75197593362536},
      {12.119585335014543, -5.09642420342322, -2.2848713898322885},
      {10.00861710434924, -6.902310586092278, -3.4173851875461456},
      {10.567742062089973, -5.156434554493332, -7.243518505129284},
      {12.678710292755277, -3.350548171824275, -6.111004707415427},
      {13.880279605782158, -5.675163289123017, -4.643900163622355},
      {11.769311375116853, -7.481049671792073, -5.776413961336212},
      {10.968265166432266, -5.931306260259579, -6.754483657198261},
      {10.381367076176396, -5.738393231692981, -5.968140732601571},
      {10.781890180518689, -6.513264937459228, -5.479105884670547},
      {11.36878827077456, -6.706177966025827, -6.2654488092672365},
      {13.079233397097571, -4.125419877590522, -5.621969859484404},
      {12.4923353068417, -3.9325068490239237, -4.835626934887714},
      {12.892858411183994, -4.7073785547901705, -4.34659208695669},
      {13.479756501439864, -4.900291583356769, -5.132935011553379},
      {9.510703868210793, -3.9757333412371842, -4.506985132101264},
      {10.097601958466665, -4.168646369803783, -5.293328056697954},
      {10.801258035355099, -3.5666842422474305, -4.915823457460002},
      {10.214359945099227, -3.3737712136808318, -4.129480532863313},
      {10.712273181237673, -6.300348458535925, -3.0398805883081934},
      {11.299171271493545, -6.493261487102524, -3.8262235129048827},
      {12.002827348381981, -5.891299359546172, -3.44871891366693},
      {11.41592925812611, -5.698386330979573, -2.6623759890702408},
  };
  const std::vector<std::vector<Index>> F{
      {3, 0, 4, 8, 9, 10, 11, 7}, {1, 2, 6, 15, 14, 13, 12, 5}, {0, 16, 17, 18, 19, 1, 5, 4}, {2, 23, 22, 21, 20, 3, 7, 6}, {4, 5, 12, 8}, {11, 15, 6, 7}, {13, 9, 8, 12}, {10, 14, 15, 11}, {9, 13, 14, 10}, {0, 3, 20, 16}, {19, 23, 2, 1}, {16, 20, 21, 17}, {23, 19, 18, 22}, {17, 21, 22, 18}};
  const BRep b = build_brep(P, F, "nonsweepable moved (seed 14)");
  classify::ClassifyOptions co;
  co.rules = classify::Rules::derived;
  const generate::Plan plan = generate::plan_from_classification(b, classify::classify(b, co));
  const generate::Plc g = generate::build_plc(b, plan.cuts);
  funsheet::Plc in = tetgen_input(g);
  TetgenOptions once{"a5.92337"};
  once.retry_unmerged = false;
  try {
    tetrahedralize_plc(in, once);
    GTEST_SKIP() << "TetGen no longer lists stale facet triangles on this PLC: the retry is not exercised here";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is not a face of its tetrahedra"), std::string::npos) << e.what();
  }
  std::string used;
  const TetMesh m = tetrahedralize_plc(in, TetgenOptions{"a5.92337"}, &used);
  EXPECT_EQ(used, "Ma5.92337");
  // Every listed triangle is a face of a tetrahedron (counted here from the tets alone).
  std::set<std::array<Index, 3>> faces;
  for (const auto& T : m.tets)
    for (int k = 0; k < 4; ++k) {
      std::array<Index, 3> f{T[(k + 1) % 4], T[(k + 2) % 4], T[(k + 3) % 4]};
      std::sort(f.begin(), f.end());
      faces.insert(f);
    }
  for (const auto& t : m.tagged_triangles) {
    std::array<Index, 3> f{t[0], t[1], t[2]};
    std::sort(f.begin(), f.end());
    EXPECT_TRUE(faces.count(f)) << t[0] << " " << t[1] << " " << t[2];
  }
  // And the generator builds the unmoved model's 168 blocks from it.
  generate::GenerateOptions go;
  go.refine = 1;
  go.max_volume = 5.9233690588659;
  const generate::GenerateResult r = generate::generate_from_plan(b, plan, go);
  EXPECT_EQ(generate::result_status(r), "ok") << r.failure;
  EXPECT_EQ(r.blocks.num_hexes(), 168);
  EXPECT_EQ(r.tetgen_switches.substr(0, 1), "M");
}

TEST(PlcTetgen, ALoopOfTetgenIsStoppedAndRetriedOnARotatedPlc) {
  // nonsweepable.off under a rigid motion the rigid-motion property drew (seed
  // 2590475900087985311), paper's table, coarsest tets: TetGen 1.5.0 loops for ever in
  // recoversegments -> finddirection on its PLC. The child process is stopped after
  // TetgenOptions::time_limit_s and the PLC retried turned, as for a crash.
  const std::vector<Vec3> P{
      {-0.68000000000000005, -3.3250000000000002, -2.6960000000000002},
      {1.2994006798716611, -1.6801494102434855, -4.2375704608941014},
      {-0.95403715635859665, -0.17897207090374367, -5.5292687670394454},
      {-2.933437836230258, -1.8238226606602583, -3.9876983061453437},
      {-0.61682669258697054, -1.3147927636110501, -0.4700000000000002},
      {1.3625739872846907, 0.33005782614546453, -2.0115704608941014},
      {-0.89086384894556714, 1.8312351654852064, -3.3032687670394449},
      {-2.8702645288172284, 0.18638457572869171, -1.7616983061453437},
      {-1.3679726379970565, -0.81440031716446937, -0.90056610204844789},
      {-1.389030407134733, -1.4844693959607862, -1.6425661020484479},
      {-2.140176352544819, -0.98407694951420543, -2.073132204096896},
      {-2.1191185834071424, -0.31400787071788905, -1.3311322040968958},
      {0.61142804187460487, 0.83045027259204485, -2.4421365629425495},
      {0.59037027273692833, 0.1603811937957289, -3.1841365629425495},
      {-0.16077567267315762, 0.66077364024230967, -3.6147026649909972},
      {-0.13971790353548119, 1.3308427190386256, -2.8727026649909972},
      {-0.020199773376113006, -2.776716470081162, -3.2098568202980342},
      {0.00085799576156353474, -2.1066473912848451, -2.4678568202980342},
      {0.66065822238545058, -1.5583638613660069, -2.9817136405960678},
      {0.63960045324777404, -2.2284329401623237, -3.7237136405960678},
      {-2.2736376096063711, -1.2755391307414201, -4.5015551264433773},
      {-2.2525798404686945, -0.60547005194510328, -3.7595551264433773},
      {-1.5927796138448072, -0.057186522026265063, -4.2734119467414118},
      {-1.6138373829824837, -0.72725560082258189, -5.0154119467414109},
  };
  const std::vector<std::vector<Index>> F{
      {3, 0, 4, 8, 9, 10, 11, 7}, {1, 2, 6, 15, 14, 13, 12, 5}, {0, 16, 17, 18, 19, 1, 5, 4}, {2, 23, 22, 21, 20, 3, 7, 6}, {4, 5, 12, 8}, {11, 15, 6, 7}, {13, 9, 8, 12}, {10, 14, 15, 11}, {9, 13, 14, 10}, {0, 3, 20, 16}, {19, 23, 2, 1}, {16, 20, 21, 17}, {23, 19, 18, 22}, {17, 21, 22, 18}};
  const BRep b = build_brep(P, F, "nonsweepable moved (a TetGen loop)");
  const generate::Plan plan = generate::plan_from_classification(b, classify::classify(b, classify::ClassifyOptions{}));
  const generate::Plc g = generate::build_plc(b, plan.cuts);
  funsheet::Plc in = tetgen_input(g);
  TetgenOptions once{"Y"};
  once.retry_rotated = false;
  once.time_limit_s = 3;
  try {
    tetrahedralize_plc(in, once);
    GTEST_SKIP() << "TetGen no longer loops on this PLC: the time limit is not exercised here";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("ran longer than 3 s"), std::string::npos) << e.what();
  }
  generate::GenerateOptions go;
  go.refine = 1;
  go.tetgen_time_limit_s = 3;
  const generate::GenerateResult r = generate::generate_from_plan(b, plan, go);
  EXPECT_EQ(generate::result_status(r), "ok") << r.failure;
  EXPECT_EQ(r.blocks.num_hexes(), 48);  // the unmoved model's, paper's table
}

TEST(PlcTetgen, TorusAndTrayWithAStepGiveAPlcWithoutSliversThatTetgenMeshes) {
  // nightmare_of_polycubes' cuboid torus and tray with a step (STEP), derived table. Their
  // sections y = 900 and y = 1000 run along the face x = 1000 past a model vertex that
  // exact_planar put 9e-13 off their border, and an extension's corner lies on another
  // cut's border up to 7e-11: the PLC had points 1e-12 apart and triangles 1e-11 high, TetGen
  // merged the points and crashed (signal 11, also on rotated PLCs). Now every such point is
  // on the border it is near, exactly: no two PLC points are within 1e-9 of the diagonal (the
  // validator), no triangle is lower than that, and TetGen meshes the PLC without a flat tet.
  for (const char* name : {"cuboid_torus_with_step.step", "cuboid_tray_with_step.step"}) {
    SCOPED_TRACE(name);
    const std::filesystem::path f =
        std::filesystem::path(FUNSHEET_SHARED_DIR) / "external/models/nightmare_of_polycubes" / name;
    if (!std::filesystem::exists(f)) GTEST_SKIP() << f << " absent";
    const BRep b = read_model(f.string());
    classify::ClassifyOptions co;
    co.solver = classify::Solver::exact;
    co.rules = classify::Rules::derived;
    const classify::Classification c = classify::classify(b, co);
    ASSERT_TRUE(c.valid);
    const generate::Plan plan = generate::plan_from_classification(b, c);
    generate::Plc plc;
    ASSERT_NO_THROW(plc = generate::build_plc(b, plan.cuts));
    EXPECT_TRUE(generate::validate_plc(plc, 1).empty());
    const double diag = bbox_diagonal(plc.points);
    for (const auto& t : plc.triangles) {
      const Vec3 &p = plc.points[t[0]], &q = plc.points[t[1]], &r = plc.points[t[2]];
      const double longest = std::max({norm(q - p), norm(r - q), norm(p - r)});
      ASSERT_GT(norm(cross(q - p, r - p)) / longest, 1e-9 * diag);  // twice the area / base: the height
    }
    TetgenOptions o;
    o.switches = "Y";
    o.retry_rotated = false;  // the PLC itself must go through
    TetMesh m;
    ASSERT_NO_THROW(m = tetrahedralize_plc(tetgen_input(plc), o));
    size_t flat = 0;
    for (const auto& t : m.tets) {
      const Vec3 &a = m.nodes[t[0]], &bb = m.nodes[t[1]], &cc = m.nodes[t[2]], &d = m.nodes[t[3]];
      double L = 0;
      for (const Vec3& e : {bb - a, cc - a, d - a, cc - bb, d - bb, d - cc}) L = std::max(L, norm(e));
      flat += std::abs(dot(bb - a, cross(cc - a, d - a))) <= 1e-12 * L * L * L;  // as step 2 counts them
    }
    EXPECT_EQ(flat, 0u);
  }
}
