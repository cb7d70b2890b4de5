#include "cli/analysis.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "model/brep.hpp"
#include "model/read_model.hpp"

namespace funsheet::cli {

using nlohmann::json;

void add_analysis_options(CLI::App& app, AnalysisOptions& o) {
  app.add_option("MESH", o.mesh_path, "hex mesh (.vtk, .msh, .mesh, .exo)")->required();
  app.add_option("--model", o.model_path,
                 "geometric model (OFF/OBJ/STL/PLY, or VTK tet mesh boundary); default: "
                 "surfaces inferred from the mesh boundary by the feature angle");
  app.add_option("--feature-angle", o.feature_angle,
                 "degrees; boundary quads whose normals differ by less are on one surface "
                 "(default 30; also segments triangle models)")
      ->check(CLI::Range(0.0, 180.0));
  app.add_option("--tolerance", o.tolerance,
                 "model association distance (default 1e-3 of the model's bounding box)");
  app.add_flag("--allow-invalid", o.allow_invalid,
               "check even when the mesh has combinatorial validity problems (non-manifold "
               "boundary, face in 3 hexes, ...) instead of rejecting it");
}

std::unique_ptr<Analysis> analyse(const AnalysisOptions& o) {
  auto a = std::make_unique<Analysis>();
  a->options = o;
  io::Warnings w;
  a->mesh = io::read_hex_mesh(o.mesh_path, &w);
  for (auto& x : w) a->warnings.push_back(x);  // each already names the file
  if (a->mesh.hexes.empty()) throw Error(o.mesh_path + ": the mesh has no hexahedron");
  if (!(o.feature_angle > 0 && o.feature_angle <= 180))
    throw Error("--feature-angle " + std::to_string(o.feature_angle) + ": must be in (0, 180]");
  Topology topo = build_topology(a->mesh, /*with_adjacency=*/false);
  a->diagnostics = validate(a->mesh, topo);
  size_t combinatorial = 0;
  const Diagnostic* first = nullptr;
  for (const auto& d : a->diagnostics)
    if (is_combinatorial(d.problem)) {
      ++combinatorial;
      if (!first) first = &d;
    }
  if (combinatorial && !o.allow_invalid)
    throw Error(o.mesh_path + ": invalid hex mesh: " + first->message + " (" +
                std::to_string(combinatorial) +
                " combinatorial problem(s); --allow-invalid checks it anyway)");
  auto associate = [&](const Topology& t) {
    if (o.model_path.empty()) return infer_association(a->mesh, t, o.feature_angle);
    ModelOptions mo;
    mo.feature_angle_deg = o.feature_angle;
    const BRep model = read_model(o.model_path, mo);
    return associate_with_model(a->mesh, t, model, o.tolerance);
  };
  a->dual = std::make_unique<MeshAnalysis>(a->mesh, std::move(topo), associate, !o.keep_intermediates);
  for (auto& x : a->dual->assoc.warnings) a->warnings.push_back(x);
  a->report = is_fundamental(a->dual->on_model);
  return a;
}

namespace {

Index count_flags(const std::vector<char>& v) {
  return static_cast<Index>(std::count_if(v.begin(), v.end(), [](char c) { return c != 0; }));
}

json id_or_null(Index k) { return k == kNone ? json(nullptr) : json(k); }

double min_scaled_jacobian(const HexMesh& m) {
  double s = 1e300;
  for (Index h = 0; h < m.num_hexes(); ++h) s = std::min(s, scaled_jacobian(m, h));
  return s;
}

}  // namespace

json counts_json(const Analysis& a) {
  const MeshAnalysis& dual = *a.dual;
  json j;
  j["mesh"] = a.options.mesh_path;
  j["hexes"] = a.mesh.num_hexes();
  j["nodes"] = a.mesh.num_nodes();
  j["edges"] = dual.topo.num_edges();
  j["faces"] = dual.topo.num_faces();
  j["boundary_faces"] = dual.topo.boundary_faces.size();
  j["sheets"] = dual.sheets.count();
  j["chords"] = dual.chords.count();
  j["self_intersecting_sheets"] = count_flags(dual.sheets.self_intersecting);
  j["self_touching_sheets"] = count_flags(dual.sheets.self_touching);
  j["closed_sheets"] = count_flags(dual.sheets.closed);
  j["model"] = {{"source", a.options.model_path.empty() ? "inferred" : a.options.model_path},
                {"feature_angle", a.options.feature_angle},
                {"surfaces", dual.assoc.num_surfaces},
                {"curves", dual.assoc.num_curves()},
                {"vertices", dual.assoc.num_vertices},
                {"unassociated_faces", dual.assoc.unassociated_faces.size()}};
  return j;
}

json check_json(const Analysis& a) {
  const MeshAnalysis& dual = *a.dual;
  json j = counts_json(a);
  const auto& L = a.report.levels;
  j["surfaces"] = json::array();
  for (int s = 0; s < dual.assoc.num_surfaces; ++s) {
    const Capture& c = L.surfaces[s];
    json by = json::array();
    if (c.captures)
      by.push_back({{"sheet", c.sheet},
                    {"level", a.report.levels.sheets[c.sheet].level1.empty() ? 2 : 1}});
    j["surfaces"].push_back({{"id", s},
                             {"faces", dual.on_model.surface_hexfaces[s].size()},
                             {"hexes", c.hexes},
                             {"captured_by", by},
                             {"candidate_sheet", id_or_null(c.sheet)},
                             {"transversal_sheets", transversal_sheets(dual.on_model, s)},
                             {"reason", c.reason()}});
  }
  j["curves"] = json::array();
  for (int k = 0; k < dual.assoc.num_curves(); ++k) {
    std::set<Index> fun;
    json sides = json::array();
    for (const ChordCapture& x : L.curves[k]) {
      if (x.fundamental) fun.insert(x.chord);
      sides.push_back({{"surface", x.surface},
                       {"chord", id_or_null(x.chord)},
                       {"fundamental", x.fundamental},
                       {"reason", x.reason()}});
    }
    j["curves"].push_back({{"id", k},
                           {"surfaces", dual.assoc.curve_surfaces[k]},
                           {"fundamental_chords", std::vector<Index>(fun.begin(), fun.end())},
                           {"level3_sheets", L.curve_level3[k]},
                           {"sides", sides}});
  }
  j["fun_sheets"] = json::array();
  for (Index P = 0; P < dual.sheets.count(); ++P) {
    const SheetLevels& s = L.sheets[P];
    if (!s.fun()) continue;
    j["fun_sheets"].push_back({{"sheet", P}, {"levels", s.levels()}, {"level1_surfaces", s.level1},
                               {"level2_surfaces", s.level2}, {"level3_curves", s.level3}});
  }
  j["fundamental"] = a.report.fundamental;
  j["violations"] = json::array();
  for (const Violation& v : a.report.violations)
    j["violations"].push_back({{"definition", v.definition}, {"entity", v.entity}, {"reason", v.reason}});
  json diag = json::array();
  size_t comb = 0, geom = 0;
  for (const Diagnostic& d : a.diagnostics) {
    (is_combinatorial(d.problem) ? comb : geom)++;
    diag.push_back({{"problem", to_string(d.problem)}, {"entity", d.entity}, {"message", d.message}});
  }
  j["validity"] = {{"valid", a.diagnostics.empty()},
                   {"combinatorial_problems", comb},
                   {"geometric_problems", geom},
                   {"min_scaled_jacobian", min_scaled_jacobian(a.mesh)},
                   {"diagnostics", diag}};
  j["warnings"] = a.warnings;
  return j;
}

json sheets_json(const Analysis& a) {
  const MeshAnalysis& dual = *a.dual;
  json j;
  j["mesh"] = a.options.mesh_path;
  j["sheets"] = json::array();
  const auto& L = a.report.levels;
  for (Index P = 0; P < dual.sheets.count(); ++P) {
    std::set<int> touched;
    for (Index h : dual.sheets.sheet_hexes[P])
      for (int lf = 0; lf < 6; ++lf) {
        int s = dual.assoc.face_surface[dual.topo.hex_faces[h][lf]];
        if (s >= 0) touched.insert(s);
      }
    const SheetLevels& s = L.sheets[P];
    j["sheets"].push_back({{"id", P},
                           {"hexes", dual.sheets.sheet_hexes[P].size()},
                           {"edges", dual.sheets.sheet_edges[P].size()},
                           {"self_intersecting", dual.sheets.self_intersecting[P] != 0},
                           {"self_touching", dual.sheets.self_touching[P] != 0},
                           {"closed", dual.sheets.closed[P] != 0},
                           {"surfaces_touched", std::vector<int>(touched.begin(), touched.end())},
                           {"levels", s.levels()},
                           {"level1_surfaces", s.level1},
                           {"level2_surfaces", s.level2},
                           {"level3_curves", s.level3}});
  }
  j["chords"] = json::array();
  for (Index k = 0; k < dual.chords.count(); ++k) {
    bool closed = true;
    for (Index h : dual.chords.chord_hexes[k])
      for (int ax = 0; ax < 3; ++ax)
        if (dual.chords.hex_chord[h][ax] == k)
          for (int lf : {2 * ax, 2 * ax + 1})
            if (dual.topo.face_valence[dual.topo.hex_faces[h][lf]] == 1) closed = false;
    j["chords"].push_back({{"id", k},
                           {"hexes", dual.chords.chord_hexes[k].size()},
                           {"sheets", dual.chords.chord_sheets[k]},
                           {"self_intersection", dual.chords.chord_sheets[k][0] == dual.chords.chord_sheets[k][1]},
                           {"closed", closed}});
  }
  return j;
}

std::string check_summary(const Analysis& a) {
  const MeshAnalysis& dual = *a.dual;
  std::ostringstream o;
  const auto& L = a.report.levels;
  o << a.options.mesh_path << ": " << a.mesh.num_hexes() << " hexes, " << a.mesh.num_nodes()
    << " nodes, " << dual.topo.num_edges() << " edges, " << dual.topo.num_faces() << " faces ("
    << dual.topo.boundary_faces.size() << " on the boundary)\n";
  o << "dual: " << dual.sheets.count() << " sheets (" << count_flags(dual.sheets.self_intersecting)
    << " self-intersecting, " << count_flags(dual.sheets.self_touching) << " self-touching), "
    << dual.chords.count() << " chords\n";
  o << "model (" << (a.options.model_path.empty() ? "inferred, feature angle " + std::to_string(int(a.options.feature_angle)) + " deg" : a.options.model_path)
    << "): " << dual.assoc.num_surfaces << " surfaces, " << dual.assoc.num_curves() << " curves, "
    << dual.assoc.num_vertices << " vertices\n";
  size_t comb = 0, geom = 0;
  for (const Diagnostic& d : a.diagnostics) (is_combinatorial(d.problem) ? comb : geom)++;
  o << "validity: " << (a.diagnostics.empty() ? "valid" : std::to_string(comb) + " combinatorial, " +
                                                              std::to_string(geom) + " geometric problem(s)")
    << "\n";
  const int show = 40;
  for (int s = 0; s < dual.assoc.num_surfaces && s < show; ++s) {
    const Capture& c = L.surfaces[s];
    o << "  surface " << s << " (" << dual.on_model.surface_hexfaces[s].size() << " faces): ";
    if (c.captures)
      o << "captured by sheet " << c.sheet << " (level "
        << (L.sheets[c.sheet].level1.empty() ? 2 : 1) << ")\n";
    else
      o << "not captured (" << transversal_sheets(dual.on_model, s).size() << " sheets cross it)\n";
  }
  if (dual.assoc.num_surfaces > show) o << "  ... " << dual.assoc.num_surfaces - show << " more surfaces\n";
  for (int k = 0; k < dual.assoc.num_curves() && k < show; ++k) {
    o << "  curve " << k << " (surfaces " << dual.assoc.curve_surfaces[k][0] << ", "
      << dual.assoc.curve_surfaces[k][1] << "): fundamental chords";
    for (const ChordCapture& x : L.curves[k]) o << " " << (x.fundamental ? std::to_string(x.chord) : "-");
    o << "; level 3 sheets";
    if (L.curve_level3[k].empty()) o << " none";
    for (Index P : L.curve_level3[k]) o << " " << P;
    o << "\n";
  }
  if (dual.assoc.num_curves() > show) o << "  ... " << dual.assoc.num_curves() - show << " more curves\n";
  int l1 = 0, l2 = 0, l3 = 0;
  for (const auto& s : L.sheets) l1 += !s.level1.empty(), l2 += !s.level2.empty(), l3 += !s.level3.empty();
  o << "fun sheets: " << l1 << " level 1, " << l2 << " level 2, " << l3 << " level 3\n";
  o << "fundamental (Def. 14): " << (a.report.fundamental ? "yes" : "no") << "\n";
  const size_t vshow = 20;
  for (size_t i = 0; i < a.report.violations.size() && i < vshow; ++i) {
    const Violation& v = a.report.violations[i];
    o << "  " << v.definition << ", " << v.entity << ": " << v.reason << "\n";
  }
  if (a.report.violations.size() > vshow)
    o << "  ... " << a.report.violations.size() - vshow << " more violations (--json lists all)\n";
  return o.str();
}

io::Fields check_fields(const Analysis& a) {
  const MeshAnalysis& dual = *a.dual;
  io::Fields f;
  const Index nh = a.mesh.num_hexes();
  auto cell = [&](const std::string& name, bool integer) -> std::vector<double>& {
    f.cell.push_back({name, std::vector<double>(nh), 1, integer});
    return f.cell.back().values;
  };
  for (int g = 0; g < 3; ++g) {
    auto& v = cell("sheet_" + std::to_string(g), true);
    for (Index h = 0; h < nh; ++h) v[h] = dual.sheets.hex_sheet[h][g];
  }
  for (int ax = 0; ax < 3; ++ax) {
    auto& v = cell("chord_" + std::to_string(ax), true);
    for (Index h = 0; h < nh; ++h) v[h] = dual.chords.hex_chord[h][ax];
  }
  const auto& L = a.report.levels.sheets;
  for (int g = 0; g < 3; ++g) {
    auto& v = cell("level_" + std::to_string(g), true);
    for (Index h = 0; h < nh; ++h) {
      const SheetLevels& s = L[dual.sheets.hex_sheet[h][g]];
      v[h] = (s.level1.empty() ? 0 : 1) + (s.level2.empty() ? 0 : 2) + (s.level3.empty() ? 0 : 4);
    }
  }
  {
    auto& v = cell("valid", true);
    std::fill(v.begin(), v.end(), 1.0);
    for (const Diagnostic& d : a.diagnostics)
      if ((d.problem == Problem::RepeatedNode || d.problem == Problem::DuplicateHex ||
           d.problem == Problem::NonPositiveJacobian) &&
          d.entity >= 0 && d.entity < nh)
        v[d.entity] = 0;
  }
  {
    auto& v = cell("scaled_jacobian", false);
    for (Index h = 0; h < nh; ++h) v[h] = scaled_jacobian(a.mesh, h);
  }
  auto ent = node_entities(a.mesh, dual.topo, dual.assoc);
  io::Field dim{"entity_dim", {}, 1, true}, id{"entity_id", {}, 1, true};
  for (const NodeEntity& e : ent) dim.values.push_back(e.dim), id.values.push_back(e.id);
  f.point.push_back(std::move(dim));
  f.point.push_back(std::move(id));
  return f;
}

}  // namespace funsheet::cli
