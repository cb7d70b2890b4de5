#pragma once
// Shared by `funsheet check` and `funsheet sheets`: read a hex mesh, validate it, build its
// dual and its geometric association (inferred or from a model file), run the paper's
// definitions (fundamental/fundamental.hpp), and turn the result into JSON / VTK fields.
#include <CLI/CLI.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "dual/sheets.hpp"
#include "fundamental/analysis.hpp"
#include "fundamental/association.hpp"
#include "fundamental/fundamental.hpp"
#include "io/mesh_io.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"

namespace funsheet::cli {

struct AnalysisOptions {
  std::string mesh_path;
  std::string model_path;               // empty: association inferred from the boundary
  double feature_angle = kDefaultFeatureAngle;
  double tolerance = 0;                 // model association; <= 0: 1e-3 of the model's bbox
  bool allow_invalid = false;           // go on despite combinatorial validity problems
  /// false (funsheet check): once the stage that last reads them is done, free the arrays
  /// that no output of check (check_json, check_summary, check_fields) reads, leaving them
  /// empty: topo.face_valence, topo.hex_faces, sheets.edge_sheet, sheets.sheet_edges,
  /// chords.face_chord. Their counts (faces, edges, sheets, chords) stay available.
  bool keep_intermediates = true;
};

struct Analysis {
  AnalysisOptions options;
  HexMesh mesh;
  std::vector<Diagnostic> diagnostics;
  /// The mesh's dual and association (fundamental/analysis.hpp); its topology built without
  /// edge_hexes and node_hexes (build_topology(mesh, false)), lean unless keep_intermediates.
  std::unique_ptr<MeshAnalysis> dual;
  FundamentalReport report;
  std::vector<std::string> warnings;
};

/// Throws Error "<file>: <problem>" on unreadable input, an empty mesh, or (unless
/// allow_invalid) a combinatorially invalid mesh.
std::unique_ptr<Analysis> analyse(const AnalysisOptions& options);

/// Adds the options shared by check and sheets to a command.
void add_analysis_options(CLI::App& app, AnalysisOptions& o);

nlohmann::json counts_json(const Analysis& a);
nlohmann::json check_json(const Analysis& a);
nlohmann::json sheets_json(const Analysis& a);
std::string check_summary(const Analysis& a);

/// The VTK fields of a check: cell data sheet_0/1/2, chord_0/1/2, level_0/1/2 (bitmask of
/// the levels of the sheet through each edge group: 1 level 1, 2 level 2, 4 level 3),
/// valid, scaled_jacobian; point data entity_dim, entity_id.
io::Fields check_fields(const Analysis& a);

}  // namespace funsheet::cli
