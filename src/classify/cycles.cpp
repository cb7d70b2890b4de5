// Cycles of Type 2 curves, virtual curves, cuts and fun sheets (Sect. 3.2, 3.3 step 4).
#include "classify/cycles.hpp"

#include <algorithm>
#include <numeric>

#include "classify/decompose.hpp"
#include "mesh/bbox.hpp"
#include "model/read_model.hpp"

namespace funsheet::classify {
namespace {

// Position of curve c at vertex v when arriving through end `end` of c.
int position_at(const BRep& b, int v, int c, int end) {
  const auto& cs = b.vertices[v].curves;
  int seen = 0;
  for (std::size_t k = 0; k < cs.size(); ++k)
    if (cs[k] == c) {
      // a curve with both ends at v appears twice: end 0 takes the first, end 1 the second
      if (b.curves[c].vertices[0] != b.curves[c].vertices[1] || seen == end) return static_cast<int>(k);
      ++seen;
    }
  return -1;
}

// The Type 2 curve continuing curve c through vertex v (opposite position), or -1.
int partner(const BRep& b, const CurveTypes& t, int v, int k) {
  const auto& cs = b.vertices[v].curves;
  const int n = static_cast<int>(cs.size());
  if (n % 2) return -1;
  const int k2 = (k + n / 2) % n;
  return t[cs[k2]] == 2 ? k2 : -1;
}

}  // namespace

std::vector<Cycle> type2_cycles(const BRep& b, const CurveTypes& t) {
  std::vector<Cycle> out;
  std::vector<char> used(b.curves.size(), 0);
  // Walk from vertex v along curve c (leaving v); returns when the chain ends or closes.
  auto walk = [&](Cycle& cy, int v, int c) {
    const int start_c = c;
    for (;;) {
      used[c] = 1;
      cy.vertices.push_back(v);
      cy.curves.push_back(c);
      const auto& cv = b.curves[c].vertices;
      const int end = cv[0] == v && cv[1] != v ? 1 : (cv[0] == v ? 1 : 0);
      const int w = cv[end];
      const int k = position_at(b, w, c, end);
      const int k2 = k < 0 ? -1 : partner(b, t, w, k);
      const int c2 = k2 < 0 ? -1 : b.vertices[w].curves[k2];
      if (c2 == start_c && k2 >= 0) {  // back to the start: closed
        cy.closed = true;
        return;
      }
      if (c2 < 0 || used[c2]) {
        cy.vertices.push_back(w);
        return;
      }
      v = w;
      c = c2;
    }
  };
  // Open chains first, from their end with the smaller input point index.
  std::vector<int> order(b.vertices.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int x, int y) { return b.vertices[x].point < b.vertices[y].point; });
  for (int v : order) {
    const auto& cs = b.vertices[v].curves;
    for (std::size_t k = 0; k < cs.size(); ++k) {
      const int c = cs[k];
      if (t[c] != 2 || used[c] || partner(b, t, v, static_cast<int>(k)) >= 0) continue;
      Cycle cy;
      walk(cy, v, c);
      out.push_back(std::move(cy));
    }
  }
  // Closed chains (every vertex on them passes the chain through).
  for (std::size_t c = 0; c < b.curves.size(); ++c) {
    if (t[c] != 2 || used[c]) continue;
    Cycle cy;
    if (b.curves[c].vertices[0] < 0) {  // a closed curve without vertices
      used[c] = 1;
      cy.curves.push_back(static_cast<int>(c));
      cy.closed = true;
    } else {
      walk(cy, b.curves[c].vertices[0], static_cast<int>(c));
    }
    out.push_back(std::move(cy));
  }
  return out;
}

Decomposition decompose(const BRep& b, const CurveTypes& t) {
  const parts::Context x(b, t);
  Decomposition d;
  d.cycles = type2_cycles(b, t);
  parts::cut_cycles(x, d);
  UnionFind glued = parts::glued_surfaces(x);
  const auto extensions = parts::extension_cuts(x, glued, d);
  parts::level12_sheets(x, glued, extensions, d);
  parts::level3_sheets(x, glued, d);
  add_axial_cuts(b, x.solid(), d);
  return d;
}

namespace {

/// A solid bounded by one smooth surface of genus 0 and no curve (a sphere): its fun sheet
/// alone gives no hex (paper Sect. 3, item 5: "if you remove all the sheets but the one fundamental sheet, you
/// do not keep any hexahedron"). Three planes through its centre, along the axes, give the
/// cube-sphere's sheets: pillowed with the boundary's, their triple points are the core block
/// and the six around it (7 blocks).
std::vector<BRep::AxialPlane> centre_planes(const BRep& b) {
  BBox box;
  for (const Vec3& p : b.points) box.add(p);
  const Vec3 c = (box.lo + box.hi) * 0.5;
  const Vec3 e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::vector<BRep::AxialPlane> out;
  for (int k = 0; k < 3; ++k) {
    BRep::AxialPlane pl;
    const Vec3 u = e[(k + 1) % 3], v = e[(k + 2) % 3];
    pl.through = {c, c + u, c + v};
    pl.normal = e[k];
    out.push_back(pl);
  }
  return out;
}

}  // namespace

void add_axial_cuts(const BRep& b, const detail::Solid& solid, Decomposition& d) {
  const double scale = parts::bbox_diag(b);
  // A CAD part carries the planes it was meshed with (its facets have edges along their lines
  // on the boundary, model/cad.hpp): the section is then taken of exactly that plane.
  const bool imprinted = !b.axial_planes.empty();
  std::vector<BRep::AxialPlane> planes = imprinted ? b.axial_planes : find_axial_planes(b);
  // A faceted model's planes through the axes of more circles first: a plane fitted to one
  // circle's rounded points then joins the one of many that it is within rounding of (below).
  if (!imprinted)
    std::stable_sort(planes.begin(), planes.end(),
                     [](const BRep::AxialPlane& p, const BRep::AxialPlane& q) { return p.curves.size() > q.curves.size(); });
  if (b.curves.empty() && b.surfaces.size() == 1 && planes.empty()) {
    if (b.genus > 0 && b.cad) {
      // A CAD torus: three centre planes leave blocks whose faces would glue boundary faces
      // together (step 5 keeps a thousand THex sheets); the ring of blocks around the hole
      // with an O-grid across the tube is not planned.
      d.problems.push_back("surface 0 (genus " + std::to_string(b.genus) +
                           ") has no curve: its fun sheet alone gives no hex (Sect. 3, item 5), and the sheets a "
                           "genus above 0 needs (a ring of blocks around each hole, an O-grid across the tube) "
                           "are not planned");
      return;
    }
    // A faceted one (a polygonal torus merged into one surface by the feature angle) goes on
    // without planned sheets, to step 5's kept sheets.
    if (b.genus == 0) planes = centre_planes(b);
  }
  for (const BRep::AxialPlane& pl : planes) {
    // The plane of an earlier axial cut (two crossing bores' axes span one plane, each
    // bore's pair holding it): one cut, along the curves of both. A faceted model's axes are
    // fitted to its facets' rounded points, so its planes are one within 1e-5 of the model's
    // size (trimesh's angle block: two circles' planes 4e-7 apart, whose sections would make a
    // sliver between two sheets and PLC points 1e-15 apart); a CAD part's are exact.
    const double off = dot(pl.normal, pl.through[0]);
    const double apart = imprinted ? 1e-9 : 1e-5;
    bool same = false;
    for (Cut& o : d.cuts)
      if (o.kind == "axial" && std::abs(std::abs(dot(o.normal, pl.normal)) - 1) < 1e-9 &&
          std::abs(o.offset - off * (dot(o.normal, pl.normal) > 0 ? 1 : -1)) <= apart * scale) {
        for (int c : pl.curves)
          if (std::find(o.curves.begin(), o.curves.end(), c) == o.curves.end()) o.curves.push_back(c);
        same = true;
      }
    if (same) continue;
    std::string names;  // of its circles or arcs
    for (int c : pl.curves) names += (names.empty() ? "" : ", ") + curve_name(b, c);
    Cut cut;
    cut.kind = "axial";
    cut.normal = pl.normal;
    cut.offset = dot(pl.normal, pl.through[0]);
    cut.curves = pl.curves;
    const std::string many = pl.curves.size() > 1 ? "s " : " ";
    if (pl.concave_half_turn)
      cut.reason = "a plane normal to concave arc " + names + " at its middle: turning " +
                   std::to_string(static_cast<int>(std::lround(pl.arc_deg))) +
                   " degrees, its surface's extension would bound a region with two corners";
    else if (pl.arc_deg > 0)
      cut.reason = "a plane through the axis and the middle of arc" + many + names + ": turning " +
                   std::to_string(static_cast<int>(std::lround(pl.arc_deg))) +
                   " degrees, a block face along it would span over 90";
    else
      cut.reason = "a plane through the axis of circle" + many + names + ": the surfaces along " +
                   (pl.curves.size() > 1 ? "them" : "it") + " have no corner";
    detail::Section sec = detail::section_all(solid, pl.through, imprinted);
    cut.polygons = parts::without_rounded_corners(std::move(sec.polygons), 1e-9 * scale);
    cut.problem = cut.polygons.empty() && sec.problem.empty() ? "empty section" : sec.problem;
    if (!cut.problem.empty()) {
      d.problems.push_back("axial cut of " + names + ": " + cut.problem);
      d.cuts.push_back(std::move(cut));
      continue;
    }
    d.fun_sheets.push_back({0, {}, {static_cast<int>(d.cuts.size())}, "+"});
    d.cuts.push_back(std::move(cut));
  }
}

}  // namespace funsheet::classify
