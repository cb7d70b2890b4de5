// The corpus (corpus/*.off) read into BReps (paper Def. 7) against the hand-derived
// expectations of corpus/*.expect.json (derivations in corpus/README.md).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "model/read_model.hpp"
#include "support/corpus.hpp"

namespace fs = std::filesystem;
using funsheet::BRep;
using nlohmann::json;

namespace {

using funsheet::testing::corpus_models;
using funsheet::testing::kCorpus;

json expectation(const std::string& name) {
  std::ifstream in(kCorpus / (name + ".expect.json"));
  return json::parse(in);
}

std::pair<int, int> ends(const BRep& b, int c) {
  const auto& k = b.curves[c];
  int p = k.points.front(), q = k.points.back();
  return {std::min(p, q), std::max(p, q)};
}

std::string deg2(double d) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", d);
  return buf;
}

class Corpus : public ::testing::TestWithParam<std::string> {};

TEST_P(Corpus, EveryModelHasAnExpectation) {
  EXPECT_TRUE(fs::exists(kCorpus / (GetParam() + ".expect.json")));
}

TEST_P(Corpus, CountsGenusValencesConvexityMatchTheHandDerivation) {
  const std::string name = GetParam();
  json x = expectation(name);
  BRep b = funsheet::read_model((kCorpus / (name + ".off")).string());
  EXPECT_EQ(b.genus, x["genus"].get<int>());
  EXPECT_EQ(b.surfaces.size(), x["counts"]["surfaces"].get<std::size_t>());
  EXPECT_EQ(b.curves.size(), x["counts"]["curves"].get<std::size_t>());
  EXPECT_EQ(b.vertices.size(), x["counts"]["vertices"].get<std::size_t>());
  // valences, by input index: every listed vertex exists with that valence, and no other
  ASSERT_EQ(b.vertices.size(), x["valences"].size());
  for (auto& [idx, val] : x["valences"].items()) {
    int v = b.vertex_at(std::stoi(idx));
    ASSERT_GE(v, 0) << name << ": no vertex at input point " << idx;
    EXPECT_EQ(b.vertices[v].valence(), val.get<int>()) << name << " vertex " << idx;
  }
  // concave curves exactly as listed; all others convex
  std::set<std::pair<int, int>> concave, want;
  for (std::size_t c = 0; c < b.curves.size(); ++c)
    if (!b.curves[c].convex) concave.insert(ends(b, static_cast<int>(c)));
  for (auto& e : x["concave_curves"]) want.insert({e[0].get<int>(), e[1].get<int>()});
  EXPECT_EQ(concave, want) << name;
  for (const auto& k : b.curves) EXPECT_EQ(k.convex, k.dihedral_deg < 180);
  if (x.contains("dihedral_histogram")) {
    std::map<std::string, int> hist;
    for (const auto& k : b.curves) ++hist[deg2(k.dihedral_deg)];
    EXPECT_EQ(hist, (x["dihedral_histogram"].get<std::map<std::string, int>>())) << name;
  }
  if (x.contains("dihedral_curves"))
    for (auto& [deg, list] : x["dihedral_curves"].items())
      for (auto& e : list) {
        int c = b.curve_between(e[0].get<int>(), e[1].get<int>());
        ASSERT_GE(c, 0) << name << ": no curve " << e;
        EXPECT_EQ(deg2(b.curves[c].dihedral_deg), deg) << name << " curve " << e;
      }
}

// Opposite curves of a 4-valent vertex (curves[k], curves[k+2]) are the hand-derived pairs.
TEST_P(Corpus, OppositeCurvesOfFourValentVertices) {
  const std::string name = GetParam();
  json x = expectation(name);
  BRep b = funsheet::read_model((kCorpus / (name + ".off")).string());
  if (!x.contains("opposite_curves")) {  // then the model has no 4-valent vertex
    for (const auto& v : b.vertices) EXPECT_NE(v.valence(), 4) << name << " vertex " << v.point;
    return;
  }
  for (auto& [idx, pairs] : x["opposite_curves"].items()) {
    int v = b.vertex_at(std::stoi(idx));
    ASSERT_GE(v, 0);
    const auto& cs = b.vertices[v].curves;
    ASSERT_EQ(cs.size(), 4u) << name << " vertex " << idx;
    std::set<std::set<std::pair<int, int>>> got, want;
    using Pair = std::set<std::pair<int, int>>;
    for (int k = 0; k < 2; ++k) got.insert(Pair{ends(b, cs[k]), ends(b, cs[k + 2])});
    for (auto& p : pairs)
      want.insert(Pair{std::pair{p[0][0].get<int>(), p[0][1].get<int>()},
                       std::pair{p[1][0].get<int>(), p[1][1].get<int>()}});
    EXPECT_EQ(got, want) << name << " vertex " << idx;
  }
}

// Valence outside {3, 4} is outside the paper's table (Sect. 3.1), as listed.
TEST_P(Corpus, VerticesOutsideThePapersTable) {
  const std::string name = GetParam();
  json x = expectation(name);
  BRep b = funsheet::read_model((kCorpus / (name + ".off")).string());
  std::set<int> outside, want;
  for (const auto& v : b.vertices)
    if (v.valence() != 3 && v.valence() != 4) outside.insert(v.point);
  for (auto& i : x["paper_rules"]["outside_table"]) want.insert(i.get<int>());
  EXPECT_EQ(outside, want);
}

// Cyclic order "around the outward normal". At every vertex, consecutive curves bound a
// common surface (the sector between them). Where the polygons' angles at the vertex sum
// to less than 360 degrees, the vertex is the apex of a convex cone (or of the complement of
// one): projected along the cone's axis a (the sum of the curves' unit directions, pointing
// away from the side the surfaces' normals point to, i.e. into the material for a convex
// corner), the curves' first edges must turn counter-clockwise seen from outside, once
// around. (At a saddle vertex, angles summing to more than 360, no projection keeps the
// order; there only the shared-surface property is checked.)
TEST_P(Corpus, CurvesAreCounterClockwiseAroundTheOutwardNormal) {
  using funsheet::Vec3;
  BRep b = funsheet::read_model((kCorpus / (GetParam() + ".off")).string());
  int projected = 0;
  for (const auto& v : b.vertices) {
    const Vec3 p = b.points[v.point];
    const int n = v.valence();
    for (int k = 0; k < n; ++k) {
      const auto& s0 = b.curves[v.curves[k]].surfaces;
      const auto& s1 = b.curves[v.curves[(k + 1) % n]].surfaces;
      EXPECT_TRUE(s0[0] == s1[0] || s0[0] == s1[1] || s0[1] == s1[0] || s0[1] == s1[1])
          << GetParam() << " vertex " << v.point << ": curves " << k << " and " << k + 1 << " share no surface";
    }
    double angle_sum = 0;
    for (const auto& poly : b.polygons)
      for (std::size_t i = 0; i < poly.size(); ++i)
        if (poly[i] == v.point) {
          Vec3 u = b.points[poly[(i + poly.size() - 1) % poly.size()]] - p;
          Vec3 w = b.points[poly[(i + 1) % poly.size()]] - p;
          angle_sum += std::atan2(funsheet::norm(funsheet::cross(u, w)), funsheet::dot(u, w));
        }
    if (angle_sum > 2 * M_PI - 1e-9) continue;  // saddle
    ++projected;
    std::vector<Vec3> dirs;
    Vec3 axis, mean_normal;
    std::set<int> surfs;
    for (int c : v.curves) {
      const auto& k = b.curves[c];
      funsheet::Index q = k.points.front() == v.point ? k.points[1] : k.points[k.points.size() - 2];
      dirs.push_back(funsheet::normalized(b.points[q] - p));
      axis += dirs.back();
      for (int s : k.surfaces) surfs.insert(s);
    }
    for (int s : surfs) mean_normal += b.surfaces[s].normal;
    Vec3 out = funsheet::normalized(funsheet::dot(axis, mean_normal) < 0 ? axis * -1.0 : axis);
    double turn = 0;
    for (int i = 0; i < n; ++i) {
      Vec3 a = dirs[i] - out * funsheet::dot(dirs[i], out);
      Vec3 c = dirs[(i + 1) % n] - out * funsheet::dot(dirs[(i + 1) % n], out);
      double ang = std::atan2(funsheet::dot(funsheet::cross(a, c), out), funsheet::dot(a, c));
      EXPECT_GT(ang, 0) << GetParam() << " vertex " << v.point << " curve " << i;
      turn += ang;
    }
    EXPECT_NEAR(turn, 2 * M_PI, 1e-9) << GetParam() << " vertex " << v.point;
  }
  EXPECT_GT(projected, 0);
}

INSTANTIATE_TEST_SUITE_P(Model, Corpus, ::testing::ValuesIn(corpus_models()),
                         [](const auto& info) { return info.param; });

// The paper's Fig. 15 labels (a..i = 0..8) and the two pairs of opposite curves at the apex.
TEST(CorpusHouse, ApexOppositeCurvesAreAbAdAndAcAe) {
  BRep b = funsheet::read_model((kCorpus / "house.off").string());
  const int a = 0, bb = 1, c = 2, d = 3, e = 4;
  int va = b.vertex_at(a);
  ASSERT_GE(va, 0);
  const auto& cs = b.vertices[va].curves;
  ASSERT_EQ(cs.size(), 4u);
  auto at = [&](int k) { return cs[k % 4]; };
  int k_ab = -1;
  for (int k = 0; k < 4; ++k)
    if (at(k) == b.curve_between(a, bb)) k_ab = k;
  ASSERT_GE(k_ab, 0);
  EXPECT_EQ(at(k_ab + 2), b.curve_between(a, d));
  // b, c, d, e are counter-clockwise seen from above, so they follow each other in that order
  EXPECT_EQ(at(k_ab + 1), b.curve_between(a, c));
  EXPECT_EQ(at(k_ab + 3), b.curve_between(a, e));
}

}  // namespace
