#pragma once
// The generator (paper Sect. 3, steps 1-6): from a model to a fundamental hex mesh, to a
// block-structured mesh, to a refined mesh.
//
//   1 classify curves/vertices; cut polygons; the fun sheets to insert (S1, S2, S3)
//   2 PLC (model + cuts as internal facets, plc.hpp) -> TetGen (child process, ops/tetgen)
//   3 THex, with face labels (model surfaces, cuts)
//   4 pillow every fun sheet, level 1 then 2 then 3; Def. 14 checked: stop if it fails
//   5 extract the whole secondary set (every sheet that is not an inserted fun sheet) at once,
//     as one contraction (ops/extract_sheets.hpp); where the quotient has defects, keep the
//     secondary sheets at them (step5_extract.cpp) and report each with its defect
//   6 smooth (untangle) the block mesh with projection onto the model; refine each block;
//     smooth again (a result with kept sheets: refined at k = 1 only).
#include <array>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "classify/report.hpp"
#include "dual/sheets.hpp"
#include "fundamental/fundamental.hpp"
#include "generate/plc.hpp"
#include "io/mesh_io.hpp"
#include "io/tags.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"
#include "model/read_model.hpp"
#include "ops/quality.hpp"

namespace funsheet {
struct BRep;
}

namespace funsheet::generate {

/// One fun sheet to insert (a member of S1, S2 or S3), as the quad surface to pillow along:
/// the boundary quads of `surfaces` (from inside) and the quads of each cut in `cuts`, from
/// the given side of it.
struct FunSheetSpec {
  int level = 1;              // 1, 2 or 3; 0: a planned sheet with no level (an axial cut's)
  std::vector<int> surfaces;  // model surface ids (their boundary quads)
  struct CutSide {
    int cut = 0;   // CutPolygon::id
    int side = 1;  // +1: the side the cut's normal points to (right-hand rule on its
                   // corners), -1: the other side
  };
  std::vector<CutSide> cuts;
  std::string name;           // for messages and the report
  std::string reason;         // level 0: why it is planned (the axial cut's reason)
};

/// What step 1 decides: the cuts to embed and the fun sheets to insert.
struct Plan {
  std::vector<CutPolygon> cuts;
  std::vector<FunSheetSpec> sheets;
  nlohmann::json classification;  // the classification report (classify --json's object)
};

/// The most divisions step 6 gives a block sheet (--refine and the Hausdorff rounds).
constexpr int kMaxDivisions = 64;

struct GenerateOptions {
  ModelOptions model;       // how the model file is read (--segment, --feature-angle)
  int refine = 4;           // step 6: each sheet of the block mesh divided at least this often
  /// Step 6: the curved sheets are divided further until the refined mesh is within this
  /// fraction of the model's bounding-box diagonal (Hausdorff); 0 = refine^3 per block.
  double hausdorff_tolerance = 1e-3;
  double max_refined_hexes = 100000;  // step 6: the further divisions stop at this many hexes
  double tet_quality = 0;   // TetGen -q (radius-edge bound), 0 = off
  double max_volume = 0;    // TetGen -a (volume bound), 0 = off
  double tetgen_time_limit_s = 30;  // TetGen stopped after this (then retried rotated); 0 = none
  bool keep_stages = false; // keep one mesh per stage (--steps)
  int smooth_iterations = 100;          // block mesh (untangling)
  int smooth_iterations_refined = 30;  // refined mesh
  std::function<void(const std::string&)> progress;  // one line per stage
};

/// A secondary sheet step 5 kept, and the defect of the quotient it prevents.
struct KeptSheet {
  Index sheet = kNone;  // primal_sheets id in the block mesh
  Index hexes = 0;      // its hexes in the fundamental mesh
  std::string reason;
};

/// One contraction of step 5: how many sheets, the quotient's hexes and defects (code,
/// message), and how many sheets it made step 5 keep.
struct ExtractionRound {
  int contracted = 0;
  Index hexes = 0;
  std::vector<std::pair<std::string, std::string>> defects;
  int kept = 0;
};

/// A --steps mesh of step 5: the quotient of the first `sheets` sheets of the extracted set.
struct SubsetStage {
  std::string name;
  int sheets = 0;
  bool valid = false;
  std::string defect;  // the first, when not valid
};

/// One stage's mesh for --steps, with cell data (sheet ids and levels).
struct StageMesh {
  std::string name;    // file stem, e.g. "03_pillow_01"
  bool is_tet = false;
  TetMesh tets;
  HexMesh hexes;
  io::Fields fields;
};

// The typed result of each step (paper Sect. 3). The steps return them (steps.hpp) and do
// not write to each other's; GenerateResult, report.json's source, is all of them.

/// Step 2: the PLC (model and cuts) and TetGen's mesh of it.
struct TetStage {
  Plc plc;
  std::string tetgen_switches;  // the ones used (a retry's when TetGen was retried)
  Index tets = 0;
};

/// Why the pipeline stopped before step 5 (none: it went on).
enum class Stop {
  none,
  pillow_refused,   // step 4: a fun sheet's pillow was refused (ops/pillow.hpp's refusal)
  not_fundamental,  // step 4: the mesh after it fails Def. 14 or an inserted sheet's level
};

/// Step 4: the fundamental mesh (every fun sheet pillowed) and Def. 14 on it.
struct FundamentalStage {
  std::array<int, 3> inserted{0, 0, 0};   // fun sheets inserted per level
  int planned = 0;                        // planned sheets without a level (axial cuts)
  std::array<int, 3> fun_levels{0, 0, 0}; // sheets of each level in the fundamental mesh
  HexMesh fundamental;                    // on a stop: the mesh so far
  FaceLabels fundamental_labels;
  bool is_fundamental = false;
  std::vector<std::string> violations;  // Def. 14, one line each
  Stop stop = Stop::none;
  std::string failure;                  // the stop, in one line (empty when none)
};

/// Step 5: the extraction of the secondary set (the block mesh itself is BlockStage's).
struct ExtractStage {
  int secondary = 0;                     // secondary sheets of the fundamental mesh
  int extracted = 0;                     // of them, contracted into the block mesh
  std::vector<ExtractionRound> rounds;   // one per contraction (one when nothing is kept)
  std::vector<SubsetStage> subset_stages;
  std::vector<KeptSheet> kept;
  bool blocks_fundamental = false;       // Def. 14 on the quotient (labels: smoothing keeps them)
  std::vector<std::string> block_violations;
  QualitySummary blocks_quality_before_smoothing;  // the quotient's
};

/// Step 6, first part: the block mesh (step 5's quotient) smoothed on the model.
struct BlockStage {
  HexMesh blocks;
  FaceLabels block_labels;
  QualitySummary blocks_quality;
  bool blocks_smoothing_skipped = false;  // kept sheets and too many blocks to smooth
  int smooth_sweeps_blocks = 0;
};

/// Step 6, second part: each block refined, smoothed, measured.
struct RefinedStage {
  HexMesh refined;
  FaceLabels refined_labels;
  std::vector<Index> refined_block;  // per refined hex: the block (hex of `blocks`) it came from
  QualitySummary refined_quality;
  /// The refined mesh as placed on the model (ops/refine.hpp place_on_model), before its
  /// smoothing: valid here means valid by construction, not untangled afterwards
  /// (docs/models.md, "CAD parts").
  QualitySummary placed_quality;
  /// The blocks with a refined hex folded (scaled Jacobian <= 0) as placed or after smoothing.
  std::vector<Index> folded_blocks;
  double hausdorff = 0;  // two-sided, sampled: refined boundary vs the model's surfaces (NaN: not measured)
  std::vector<int> sheet_divisions;  // per primal sheet of `blocks`: its divisions in `refined`
  int refine_rounds = 0;             // refinements made to meet the Hausdorff tolerance
  int refine_k = 0;                  // the least divisions per sheet (opt.refine; 1 when skipped)
  std::string refine_skipped;        // non-empty: why step 6 refined at k = 1 only (kept sheets, inverted blocks)
  double hausdorff_bound = 0;        // the tolerance in model units (0: none)
  int smooth_sweeps_refined = 0;
  bool refined_run = false;          // step 6's refinement ran (generate_blocks alone: false)
};

struct GenerateResult : TetStage, FundamentalStage, ExtractStage, BlockStage, RefinedStage {
  Index thex_hexes = 0;  // step 3
  std::vector<std::pair<std::string, double>> timings_s;      // wall clock, per stage
  std::vector<std::pair<std::string, double>> timings_cpu_s;  // CPU (this process), per stage
  std::vector<StageMesh> stages;                              // --steps
};

/// The outcome in one word (report.json "status").
enum class Status {
  ok,               // blocks written, no secondary sheet kept, the block mesh fundamental,
                    // every block and refined hex with positive scaled Jacobian
  kept_sheets,      // blocks written, secondary sheets stay (whatever the quality when
                    // step 6 did not smooth the block mesh)
  inverted,         // blocks written, some block or refined hex has scaled Jacobian <= 0
  not_fundamental,  // the blocks, or the mesh after step 4, fail Def. 14
  pillow_refused,   // step 4 stopped
};
std::string to_string(Status s);
Status status(const GenerateResult& r);

/// The status of the blocks alone (steps 1-5 and the block smoothing): what the default
/// chain judges a link by. The refined mesh does not count.
Status block_status(const GenerateResult& r);

/// Why a result that is not ok is so, in one line naming the step (report.json
/// "status_reason"); empty when ok.
std::string status_reason(const GenerateResult& r);

/// to_string(status(r)).
std::string result_status(const GenerateResult& r);

/// Step 1 (classify helper's decomposition) as a plan: its cuts (every polygon of a cut
/// with the cut's index as id and its normal as "+" side) and fun sheets ("inside" for
/// surfaces; "+"/"-" of the cut's normal; a level 2 sheet continues on the "-" side of its
/// extension cuts). Throws Error when the classification is not valid or a cut has a
/// problem.
Plan plan_from_classification(const BRep& model, const classify::Classification& c);

/// Steps 1-6: classify (options), plan, generate. The plan is stored in *plan if given.
/// A failed classification is an Error (one line, with the classifier's reason).
GenerateResult generate(const BRep& model, const classify::ClassifyOptions& copt,
                        const GenerateOptions& opt, Plan* plan = nullptr);

/// What the default classification chain gave (docs/classification-default.md).
struct ChainResult {
  Plan plan;
  GenerateResult result;
  classify::ClassifyOptions used;
  std::vector<classify::ChainAttempt> attempts;  // in chain order, up to the one used
};

/// Steps 1-5 and the block smoothing with each link of classify::default_chain() in turn: a
/// link whose classification gives no plan (classify::plan_problem), whose steps 2-5 fail
/// or stop, or whose blocks' block_status is not ok is passed over; the first whose blocks
/// are ok is used. When none is, the first that wrote blocks is used (else the first that
/// stopped), so the caller reports it as usual. Step 6's refinement then runs once, on the
/// link used. Throws Error when no link gives a plan.
ChainResult generate_with_chain(const BRep& model, const GenerateOptions& opt);

/// One run of `generate_file` with a number of circle sectors: its status, the refined hexes
/// folded as placed (-1: no refined mesh) and the refined minimum scaled Jacobian.
struct SectorsTry {
  int sectors = 4;
  std::string status;  // result_status, or "error" (the run threw: `error`)
  Index placed_inverted = -1;
  double refined_min = 0;
  double wall_s = 0;
  std::string error;
  std::vector<int> eight_sector_curves;  // with sectors 4: the circles given 8 all the same
};
/// `generate`'s whole run on a model file: the model read, the plan, the result (refined once)
/// and the classification and circle sectors used.
struct FileRun {
  BRep model;
  Plan plan;
  GenerateResult result;
  classify::ClassifyOptions used;
  std::vector<classify::ChainAttempt> attempts;
  bool chain = true;  // the default classification chain (else the given options)
  int circle_sectors = 4;
  bool auto_sectors = false;
  std::vector<SectorsTry> sectors_tried;  // in order; the one kept has circle_sectors
};
/// Reads `path` (opt.model) and runs steps 1-6: the default chain, or `given` when not null.
/// With `auto_sectors` (generate --circle-sectors auto, the default): 4 circle sectors; where
/// refined hexes fold (as placed, or after smoothing) in blocks on the curved surface beside a
/// full circle, or on that surface's extension, the whole run again with 8 sectors at those circles
/// (ModelOptions::eight_sector_curves), and the better kept: status ok first, then valid as
/// placed, then the higher refined minimum scaled Jacobian (docs/models.md, "Circles").
/// Errors of the first run (a bad file, no link gives blocks) are thrown; the second run's are
/// recorded in sectors_tried.
FileRun generate_file(const std::string& path, const classify::ClassifyOptions* given, const GenerateOptions& opt,
                      bool auto_sectors);
/// report.json's "circle_sectors" (used), "eight_sector_circles" (with 4: the circles given 8),
/// "circle_sectors_choice" ("auto" or "explicit") and "circle_sectors_tried" ([{sectors,
/// eight_sector_circles, status, placed_inverted, refined_min_scaled_jacobian, wall_s, error}]).
nlohmann::json sectors_report(const FileRun& f);
/// report.json's fields on the classification used: "classification_choice" ("default
/// chain" or "explicit"), "classification_chain" ([{solver, rules, outcome, reason}]),
/// "solver_used" and "rule_used" (the vertex table: "paper" or "derived").
nlohmann::json chain_report(const std::vector<classify::ChainAttempt>& attempts,
                            const classify::ClassifyOptions& used, bool default_chain);

/// Steps 2-5 and the block smoothing for a given plan: the result has its blocks and no
/// refined mesh (refined_run false). Throws Error for bad input (invalid PLC, TetGen failure,
/// a plan whose sheets have no quads in the mesh); a refused pillow or a mesh that is not
/// fundamental after step 4 is not an exception: the result says so in `stop` and `failure`
/// (and `violations`), and steps 5-6 are not run.
GenerateResult generate_blocks(const BRep& model, const Plan& plan, const GenerateOptions& opt);

/// Step 6's refinement of a result of generate_blocks (nothing when it stopped): each block
/// refined, smoothed, measured.
void refine_blocks(const BRep& model, const GenerateOptions& opt, GenerateResult& r);

/// Steps 2-6 for a given plan: generate_blocks, then refine_blocks.
GenerateResult generate_from_plan(const BRep& model, const Plan& plan, const GenerateOptions& opt);

/// The TetGen switches used (besides the wrapper's mandatory "pQ").
std::string tetgen_switches(const GenerateOptions& opt);

/// report.json (docs/generator.md): classification, fun sheets per level, the fundamental
/// mesh, extraction, blocks, block mesh and refined mesh quality, timings.
nlohmann::json make_report(const Plan& plan, const GenerateResult& r, const GenerateOptions& opt);

/// The tags written with blocks.* and mesh.* (docs/formats.md): the boundary quads of
/// `labels` by model surface, `block` per hex (block mesh: its own index; refined mesh: the
/// block it came from), and one node set per model curve ("curve_c": the nodes on it, its
/// end vertices' included) and vertex ("vertex_v"), each node matched to the nearest model
/// curve between its two surfaces / the nearest model vertex.
io::MeshTags output_tags(const BRep& model, const HexMesh& mesh, const FaceLabels& labels, std::vector<int> block);

/// Counts of sheets per level (a sheet with several levels counts in each), and whether
/// the mesh is fundamental, with Def. 14's violations: the checks of steps 4 and 5. The
/// mesh's primal sheets and their levels are kept for the callers' further checks.
struct FundamentalSummary {
  bool fundamental = false;
  std::array<int, 3> levels{0, 0, 0};
  std::vector<char> fun;             // per sheet: has a level
  std::vector<int> lowest_level;     // per sheet: 1, 2, 3 or 0 (secondary)
  std::vector<int> level_mask;       // per sheet: bit l-1 set when it is a level l fun sheet
  int dead_secondary = 0;            // secondary sheets that self-intersect or self-touch
  std::vector<std::string> violations;
  Sheets sheets;                     // the mesh's primal sheets (Def. 3)
  FunSheetLevels sheet_levels;       // every level of each (Defs. 11-13)
};
FundamentalSummary summarize_fundamental(const HexMesh& mesh, const FaceLabels& labels);

}  // namespace funsheet::generate
