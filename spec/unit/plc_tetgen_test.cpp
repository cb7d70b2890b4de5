// TetGen on the generator's PLC: the retry on a rotated PLC when TetGen 1.5.0 crashes
// (ops/tetgen.hpp, TetgenOptions::retry_rotated).
#include <gtest/gtest.h>

#include "generate/plc.hpp"
#include "model/read_model.hpp"
#include "ops/tetgen.hpp"

using namespace funsheet;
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
  funsheet::Plc in;
  in.points = g.points;
  for (const auto& t : g.triangles) in.facets.push_back({t[0], t[1], t[2]});
  in.facet_markers = g.markers;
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
