#pragma once
// The generator's steps (paper Sect. 3), one file each, called in turn by pipeline.cpp:
//   step1_plan.cpp           classification -> Plan (cuts, fun sheets S1, S2, S3)
//   step2_tetrahedralize.cpp PLC (plc.cpp) -> TetGen
//   step3_thex.cpp           THex, face labels, the side of every cut each hex lies on
//   step4_pillow.cpp         pillow every fun sheet; Def. 14
//   step5_extract.cpp        extract the whole secondary set at once (ops/extract_sheets)
//   step6_refine.cpp         smooth the blocks on the model, refine, smooth, Hausdorff
// Internal to the generate module.
#include <array>
#include <chrono>
#include <cstdint>
#include <ctime>
#include <map>
#include <type_traits>
#include <string>
#include <vector>

#include "generate/generate.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"

namespace funsheet {
class Projector;
}

namespace funsheet::generate::detail {

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
inline double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
/// Wall and CPU time of a stage, recorded in report.json's timings_s and timings_cpu_s.
struct Stopwatch {
  Clock::time_point wall0 = Clock::now();
  double cpu0 = cpu_seconds();
};
inline void lap(GenerateResult& R, const char* stage, const Stopwatch& w) {
  R.timings_s.push_back({stage, seconds_since(w.wall0)});
  R.timings_cpu_s.push_back({stage, cpu_seconds() - w.cpu0});
}
/// Runs f() as the stage `name`: its wall and CPU time are recorded in R.
template <class F>
auto timed(GenerateResult& R, const char* name, F&& f) {
  Stopwatch w;
  if constexpr (std::is_void_v<decltype(f())>) {
    f();
    lap(R, name, w);
  } else {
    auto out = f();
    lap(R, name, w);
    return out;
  }
}
/// Where the steps put their --steps meshes: nullptr when not kept.
using Stages = std::vector<StageMesh>*;
inline void say(const GenerateOptions& o, const std::string& s) {
  if (o.progress) o.progress(s);
}

/// A stage mesh for --steps with cell data: sheet ids and level masks per edge group, the
/// scaled Jacobian, and (when `fun` is given: per inserted sheet, a (hex, edge group) of it
/// and the index of the fun sheet it is in report.json's fun_sheets.inserted) that index
/// for each sheet.
StageMesh hex_stage(std::string name, const HexMesh& m, const FaceLabels& labels,
                    const std::vector<std::array<Index, 3>>* fun = nullptr);

// ---- step 2 ----
/// TetGen on the PLC (facet markers shifted by one: TetGen's 0 is "no marker"); every face
/// of the result carries its PLC marker. `used` (when given) receives the switches of the run
/// returned (ops/tetgen.hpp: "M" + switches after a retry).
TetMesh tetrahedralize(const Plc& plc, const std::string& switches, const std::string& src, std::string* used = nullptr,
                       double time_limit_s = 30);

/// Step 2's result and the tets themselves (for step 3).
struct Tetrahedralized {
  TetStage stage;
  TetMesh mesh;
};
/// Step 2: the PLC of the model and the plan's cuts, and TetGen on it; every cut must have
/// a triangle in the tets.
Tetrahedralized tetrahedralize_step(const BRep& model, const Plan& plan, const GenerateOptions& opt,
                                    const std::string& src, Stages stages);

// ---- step 3 ----
/// A cut's plane (its first polygon's), for the side of a hex.
struct CutPlane {
  Vec3 n;
  double d = 0;
};
CutPlane cut_plane(const CutPolygon& c);

/// The cuts each face lies on, as a bit set per (hex, local face), on both hexes of an
/// interior face. FaceLabels hold one label per face, but where cuts cross along a line a
/// pillow along one of them adds faces that lie on both others (Fig. 17); step 4 reads the
/// fun sheets' quad sets from this.
using CutMask = std::uint64_t;
using CutFaces = std::vector<std::array<CutMask, 6>>;
constexpr int kMaxCuts = 64;

/// The mesh step 4 works on.
struct Working {
  HexMesh mesh;
  FaceLabels labels;
  std::vector<std::vector<signed char>> side;  // per hex, per cut: +1 / -1
  CutFaces cut_faces;
  std::map<int, int> cut_index;                // CutPolygon::id -> bit
};

/// Step 3: THex of the tets with labels (model surfaces on the boundary, cuts inside), each
/// hex's side of each cut (its centroid against the cut's plane), the cut bits of its faces.
Working thex_step(const TetMesh& tets, const Plan& plan, const std::string& src);

// ---- step 4 ----
/// An inserted fun sheet: a hex of it and its edge group there, in the mesh after step 4
/// (a pillow along a quad set of several components inserts one sheet per component: one
/// Inserted each, with the index of their plan's sheet).
struct Inserted {
  Index hex = kNone;
  int group = 0;
  int level = 1;
  std::string name;
  int spec = 0;  // index in Plan::sheets
};

/// Step 4's result and the inserted sheets (for step 5).
struct Pillowed {
  FundamentalStage stage;
  std::vector<Inserted> inserted;
};
/// Step 4: pillows every fun sheet of the plan into the THex mesh, level 1, then 2, then 3,
/// then the planned sheets; checks Def. 14 and each inserted sheet's level. A refused pillow
/// stops it (stage.stop, with the mesh so far); a plan whose sheets have no quads in the
/// mesh is an Error.
Pillowed pillow_step(Working w, const Plan& plan, const GenerateOptions& opt, const std::string& src, Stages stages);

/// One line per inserted fun sheet that does not have the level it was inserted for, given
/// the sheet each one is in the summarized mesh (kNone: it no longer exists).
std::vector<std::string> inserted_level_violations(const FundamentalSummary& fs, const std::vector<Inserted>& inserted,
                                                   const std::vector<Index>& sheet_of_inserted);

// ---- step 5 ----
/// Step 5's result and the quotient (the block mesh before smoothing).
struct Extracted {
  ExtractStage stage;
  HexMesh quotient;
  FaceLabels labels;
};
/// Extracts every sheet of the fundamental mesh that is not an inserted fun sheet, at once;
/// where the quotient has defects, keeps the secondary sheets at them (the rule is in
/// step5_extract.cpp) and contracts the rest.
/// A merged node on a curve goes onto it (into its bend where its nodes round one: ops/bends.hpp),
/// one on a surface onto that surface.
Extracted extract_step(const BRep& model, const FundamentalStage& f, const std::vector<Inserted>& inserted,
                       const Projector& targets, const GenerateOptions& opt, Stages stages);

// ---- step 6 ----
/// Step 6, first part: the quotient's curve nodes moved into their curves' bends
/// (ops/bends.hpp), then smoothed with its nodes on the model (not when secondary sheets stay
/// and it has too many hexes to smooth quickly), no curve node leaving its bend and no
/// surface node sliding onto a curve of its surface.
BlockStage smooth_blocks_step(const BRep& model, Extracted x, const Projector& targets, const GenerateOptions& opt,
                              Stages stages);

/// Step 6, second part: each block refined (at k = 1 only when secondary sheets stay),
/// smoothed again, measured.
RefinedStage refine_step(const BRep& model, const BlockStage& b, const ExtractStage& e, const Projector& targets,
                         const GenerateOptions& opt, Stages stages);

/// Two-sided Hausdorff distance between the mesh's boundary and the model's surfaces,
/// sampled (boundary nodes and quad centres; samples of every model polygon).
double hausdorff_to_model(const HexMesh& m, const FaceLabels& labels, const BRep& model, const Projector& targets);

}  // namespace funsheet::generate::detail
