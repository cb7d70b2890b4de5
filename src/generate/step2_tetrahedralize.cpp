// Step 2 (paper Sect. 3, item 1: "an initial tetrahedral mesh of G"): TetGen on the PLC of
// the model and its cuts (plc.hpp), in a child process (ops/tetgen.hpp).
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

TetMesh tetrahedralize(const Plc& plc, const std::string& switches, const std::string& src, std::string* used,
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

}  // namespace detail
}  // namespace funsheet::generate
