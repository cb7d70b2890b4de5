// funsheet example NAME -o OUT.vtk [--json] | --list: writes one of the paper's example
// meshes (mesh/examples.hpp) with its dual as cell data, for the figures (paper_figures/).
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "dual/sheets.hpp"
#include "mesh/examples.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"
#include "io/mesh_io.hpp"

namespace funsheet::cli {
namespace {

/// The dual as cell data (ParaView and paper_figures/render.py colour by it):
/// sheet_g / chord_g = the sheet through the hex's edge group g / the chord through its
/// opposite faces of axis g; sheet_multiplicity = how often the hex lies in its most
/// repeated sheet (2 or 3 where a sheet self-intersects, Def. 3).
io::Fields dual_fields(const HexMesh& m, const Sheets& sheets, const Chords& chords) {
  io::Fields f;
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
                       const Sheets& sheets, const Chords& chords) {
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
              app.add_option("-o,--output", out, "output mesh (.vtk, .msh, .mesh)");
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
                Topology t = build_topology(m);
                Sheets sheets = primal_sheets(m, t);
                Chords chords = primal_chords(m, t, sheets);
                if (!out.empty()) io::write_hex_mesh(out, m, dual_fields(m, sheets, chords));
                if (json) std::cout << summary(ex, m, t, sheets, chords).dump(2) << "\n";
                if (out.empty() && !json) throw Error("example: nothing to do: give -o OUT and/or --json");
              });
            }};

}  // namespace
}  // namespace funsheet::cli
