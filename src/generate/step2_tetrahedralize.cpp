// Step 2 (paper Sect. 3, item 1: "an initial tetrahedral mesh of G"): TetGen on the PLC of
// the model and its cuts (plc.hpp), in a child process (ops/tetgen.hpp).
#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "generate/steps.hpp"
#include "ops/tetgen.hpp"

namespace funsheet::generate {

std::string tetgen_switches(const GenerateOptions& opt) {
  // Coarse by default: boundary and cuts preserved (Y), no quality bound. A quality or
  // volume bound lets TetGen split the facets too (Y would make it ignore the bounds).
  std::ostringstream s;
  if (opt.tet_quality <= 0 && opt.max_volume <= 0) return "Y";
  if (opt.tet_quality > 0) s << "q" << opt.tet_quality;
  if (opt.max_volume > 0) s << "a" << opt.max_volume;
  return s.str();
}

namespace detail {
namespace {

/// Tets whose volume is zero to rounding (below 1e-12 of their longest edge cubed): flat
/// tets, whose THex hexes are flat too and lie on both sides of nothing.
size_t flat_tets(const TetMesh& tm) {
  size_t n = 0;
  for (const auto& t : tm.tets) {
    const Vec3 &a = tm.nodes[t[0]], &b = tm.nodes[t[1]], &c = tm.nodes[t[2]], &d = tm.nodes[t[3]];
    double L = 0;
    for (const Vec3& e : {b - a, c - a, d - a, c - b, d - b, d - c}) L = std::max(L, norm(e));
    n += std::abs(dot(b - a, cross(c - a, d - a))) <= 1e-12 * L * L * L;
  }
  return n;
}

TetMesh run_tetgen(const Plc& plc, const std::string& switches, const std::string& src, std::string* used,
                   double time_limit_s);

}  // namespace

TetMesh tetrahedralize(const Plc& plc, const std::string& switches, const std::string& src, std::string* used,
                       double time_limit_s) {
  TetMesh tm = run_tetgen(plc, switches, src, used, time_limit_s);
  // Without a quality bound (Y) TetGen 1.5 can return tets flat to rounding where many PLC
  // points lie on one plane (an axial cut through a blind hole's floor ring and tube); a
  // radius-edge bound splits them (their circumradius is unbounded).
  if (const size_t flat = flat_tets(tm); flat > 0 && switches == "Y") {
    tm = run_tetgen(plc, "q2", src, used, time_limit_s);
    if (const size_t again = flat_tets(tm); again > 0)
      throw Error(src + ": TetGen returned " + std::to_string(again) + " flat tets (zero volume), with switches pQY (" +
                  std::to_string(flat) + ") and pQq2");
  }
  return tm;
}

namespace {

TetMesh run_tetgen(const Plc& plc, const std::string& switches, const std::string& src, std::string* used,
                   double time_limit_s) {
  funsheet::Plc in;
  in.points = plc.points;
  for (size_t t = 0; t < plc.triangles.size(); ++t) {
    in.facets.push_back({plc.triangles[t][0], plc.triangles[t][1], plc.triangles[t][2]});
    in.facet_markers.push_back(plc.markers[t] + 1);  // TetGen's 0 means "no marker"
  }
  TetgenOptions o;
  o.switches = switches;
  o.time_limit_s = time_limit_s;
  TetMesh tm;
  try {
    tm = tetrahedralize_plc(in, o, used);
  } catch (const Error& e) {
    throw Error(src + ": " + e.what() + " (switches pQ" + switches + ")");
  }
  for (int& tag : tm.triangle_tags) {
    if (tag <= 0) throw Error(src + ": TetGen returned a face on no PLC facet (switches pQ" + switches + ")");
    tag -= 1;
  }
  return tm;
}

}  // namespace

Tetrahedralized tetrahedralize_step(const BRep& model, const Plan& plan, const GenerateOptions& opt,
                                    const std::string& src, Stages stages) {
  Tetrahedralized out;
  TetStage& t = out.stage;
  t.plc = build_plc(model, plan.cuts);
  std::string used;  // the requested switches, or those of TetGen's retry (ops/tetgen.hpp)
  out.mesh = tetrahedralize(t.plc, tetgen_switches(opt), src, &used, opt.tetgen_time_limit_s);
  t.tetgen_switches = used;
  t.tets = static_cast<Index>(out.mesh.tets.size());
  const std::set<int> seen(out.mesh.triangle_tags.begin(), out.mesh.triangle_tags.end());
  for (const CutPolygon& c : plan.cuts)
    if (!seen.count(cut_label(c.faces_of >= 0 ? c.faces_of : c.id)))
      throw Error(src + ": cut " + std::to_string(c.id) + " has no triangle in TetGen's mesh");
  say(opt, "step 2: PLC of " + std::to_string(t.plc.triangles.size()) + " triangles (" +
               std::to_string(plan.cuts.size()) + " cuts, " + std::to_string(t.plc.intersection_points) +
               " intersection points); TetGen -pQ" + t.tetgen_switches + ": " + std::to_string(t.tets) + " tets");
  if (stages) {
    StageMesh s;
    s.name = "01_tets";
    s.is_tet = true;
    s.tets = out.mesh;
    stages->push_back(std::move(s));
  }
  return out;
}

}  // namespace detail
}  // namespace funsheet::generate
