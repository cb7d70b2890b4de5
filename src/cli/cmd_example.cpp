// funsheet example NAME -o OUT.vtk [--json] | --list: writes one of the paper's example
// meshes (mesh/examples.hpp) with its dual as cell data, for the figures (paper_figures/).
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "dual/sheets.hpp"
#include "fundamental/analysis.hpp"
#include "fundamental/association.hpp"
#include "fundamental/fundamental.hpp"
#include "mesh/examples.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"
#include "io/mesh_io.hpp"

namespace funsheet::cli {
namespace {

/// Bit mask of a sheet's levels (Defs. 11-13): 1 = level 1, 2 = level 2, 4 = level 3;
/// 0 = secondary (not a fun sheet).
int level_mask(const SheetLevels& l) {
  return (l.level1.empty() ? 0 : 1) | (l.level2.empty() ? 0 : 2) | (l.level3.empty() ? 0 : 4);
}

/// The dual as cell data (ParaView and paper_figures/render.py colour by it):
/// sheet_g / chord_g = the sheet through the hex's edge group g / the chord through its
/// opposite faces of axis g; level_g = level_mask of sheet_g; sheet_multiplicity = how often
/// the hex lies in its most repeated sheet (2 or 3 where a sheet self-intersects, Def. 3).
io::Fields dual_fields(const HexMesh& m, const Sheets& sheets, const Chords& chords,
                       const FunSheetLevels& levels) {
  io::Fields f;
  for (int g = 0; g < 3; ++g) {
    io::Field l{"level_" + std::to_string(g), {}, 1, true};
    for (Index h = 0; h < m.num_hexes(); ++h) l.values.push_back(level_mask(levels.sheets[sheets.hex_sheet[h][g]]));
    f.cell.push_back(std::move(l));
  }
  for (int g = 0; g < 3; ++g) {
    io::Field s{"sheet_" + std::to_string(g), {}, 1, true};
    io::Field c{"chord_" + std::to_string(g), {}, 1, true};
    for (Index h = 0; h < m.num_hexes(); ++h) {
      s.values.push_back(sheets.hex_sheet[h][g]);
      c.values.push_back(chords.hex_chord[h][g]);
    }
    f.cell.push_back(std::move(s));
    f.cell.push_back(std::move(c));
  }
  io::Field mult{"sheet_multiplicity", {}, 1, true};
  for (Index h = 0; h < m.num_hexes(); ++h) {
    int k = 1;
    for (int g = 0; g < 3; ++g) k = std::max(k, sheets.multiplicity(h, sheets.hex_sheet[h][g]));
    mult.values.push_back(k);
  }
  f.cell.push_back(std::move(mult));
  return f;
}

nlohmann::json summary(const examples::Example& ex, const HexMesh& m, const Topology& t,
                       const Sheets& sheets, const Chords& chords, const Association& a,
                       const FundamentalReport& r) {
  nlohmann::json j;
  j["example"] = ex.name;
  j["figure"] = ex.figure;
  j["description"] = ex.description;
  j["nodes"] = m.num_nodes();
  j["hexes"] = m.num_hexes();
  j["sheets"] = sheets.count();
  j["chords"] = chords.count();
  std::vector<Index> si, sizes;
  for (Index s = 0; s < sheets.count(); ++s) {
    if (sheets.self_intersecting[s]) si.push_back(s);
    sizes.push_back(static_cast<Index>(sheets.sheet_hexes[s].size()));
  }
  j["self_intersecting_sheets"] = si;
  j["sheet_sizes"] = sizes;
  // The association is inferred from the boundary (feature angle 30 deg, Def. 8).
  j["surfaces"] = a.num_surfaces;
  j["curves"] = a.num_curves();
  j["vertices"] = a.num_vertices;
  nlohmann::json per = nlohmann::json::array();
  int count[4] = {0, 0, 0, 0};  // level 1, 2, 3, secondary
  for (Index s = 0; s < sheets.count(); ++s) {
    const SheetLevels& l = r.levels.sheets[s];
    per.push_back({{"sheet", s}, {"level1_surfaces", l.level1}, {"level2_surfaces", l.level2},
                   {"level3_curves", l.level3}});
    count[0] += !l.level1.empty(), count[1] += !l.level2.empty(), count[2] += !l.level3.empty();
    count[3] += !l.fun();
  }
  j["sheets_per_level"] = {{"level1", count[0]}, {"level2", count[1]}, {"level3", count[2]},
                           {"secondary", count[3]}};
  j["sheet_levels"] = per;
  j["fundamental"] = r.fundamental;
  nlohmann::json why = nlohmann::json::array();
  for (const Violation& v : r.violations) why.push_back(v.definition + " " + v.entity + ": " + v.reason);
  j["violations"] = why;
  auto problems = validate(m, t);
  double q = 1;
  for (Index h = 0; h < m.num_hexes(); ++h) q = std::min(q, scaled_jacobian(m, h));
  j["validity_problems"] = problems.size();
  j["min_scaled_jacobian"] = q;
  return j;
}

Command reg{"example", "Write one of the paper's example meshes with sheets and chords as cell data",
            [](CLI::App& app) {
              static std::string name, out;
              static bool list = false, json = false;
              app.add_option("name", name, "example name (see --list)");
              app.add_option("-o,--output", out, "output mesh (.vtk, .msh, .mesh, .exo)");
              app.add_flag("--list", list, "list the examples and the figure each illustrates");
              app.add_flag("--json", json, "print counts (sheets, chords, validity, quality) as JSON");
              app.callback([] {
                if (list) {
                  for (const auto& e : examples::all())
                    std::cout << e.name << "\tFig. " << e.figure << "\t" << e.description << "\n";
                  return;
                }
                if (name.empty()) throw Error("example: give an example name or --list");
                const examples::Example& ex = examples::find(name);
                HexMesh m = ex.build();
                const MeshAnalysis x(m, build_topology(m), [&](const Topology& t) { return infer_association(m, t); });
                FundamentalReport r = is_fundamental(x.on_model);
                if (!out.empty()) io::write_hex_mesh(out, m, dual_fields(m, x.sheets, x.chords, r.levels));
                if (json) std::cout << summary(ex, m, x.topo, x.sheets, x.chords, x.assoc, r).dump(2) << "\n";
                if (out.empty() && !json) throw Error("example: nothing to do: give -o OUT and/or --json");
              });
            }};

}  // namespace
}  // namespace funsheet::cli
