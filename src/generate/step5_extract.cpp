// Step 5 (paper Sect. 3, item 5): "extract each non-fundamental sheet s_j in S_s ... to create
// a structured block hexahedral mesh". Extracting a set of sheets is the contraction of all
// their edges, which does not depend on an order (ops/extract_sheets.hpp), so the whole
// secondary set (every sheet of the fundamental mesh that is not an inserted fun sheet) is
// extracted at once and the quotient validated once.
//
// Where the quotient has defects, some secondary sheets must stay (the paper's sphere). The
// rule, kept simple on purpose: every defect is located (the classes and hexes it names);
// the secondary sheets through the removed hexes there (a removed hex that touches at least
// two of the defect's classes, or one when it names one) are kept, each reported with the
// defect it prevents, and the rest contracted again, until the quotient is valid. A defect
// with no location (the contraction leaves no hex) keeps every secondary sheet. For parts
// whose fun sheets alone cannot give blocks (a cylinder, a through hole), the fix is to plan
// the missing sheets, not to keep THex sheets: such runs end with status kept_sheets.
#include <algorithm>
#include <set>

#include "dual/sheets.hpp"
#include "generate/steps.hpp"
#include "mesh/topology.hpp"
#include "ops/bends.hpp"
#include "ops/extract_sheets.hpp"
#include "ops/projection.hpp"
#include "ops/quality.hpp"

namespace funsheet::generate::detail {
namespace {

constexpr int kMaxRounds = 32;

/// The secondary sheets of `in_set` that the quotient's defect d asks to keep.
std::vector<Index> sheets_at(const QuotientDefect& d, const HexMesh& m, const Sheets& S, const Quotient& q,
                             const std::vector<std::vector<Index>>& removed_at_class) {
  std::set<Index> hexes;
  std::set<Index> classes(d.classes.begin(), d.classes.end());
  for (Index h : d.hexes) {
    if (q.removed[h]) hexes.insert(h);
    else
      for (Index n : m.hexes[h]) classes.insert(q.class_of[n]);
  }
  if (!classes.empty()) {
    const size_t need = std::min<size_t>(2, classes.size());
    for (Index c : classes)
      for (Index h : removed_at_class[c]) {
        if (hexes.count(h)) continue;
        std::set<Index> touched;
        for (Index n : m.hexes[h])
          if (classes.count(q.class_of[n])) touched.insert(q.class_of[n]);
        if (touched.size() >= need) hexes.insert(h);
      }
  }
  std::set<Index> out;
  for (Index h : hexes)
    for (int g = 0; g < 3; ++g)
      if (q.in_set[S.hex_sheet[h][g]]) out.insert(S.hex_sheet[h][g]);
  return {out.begin(), out.end()};
}

/// Where a merged node goes: projected onto its curve or surface of the model; a node that
/// stands for a run of nodes round a bend of its curve, into the bend (ops/bends.hpp).
ContractOptions placement(const Projector& targets, const BendPlacement& bends) {
  ContractOptions o;
  o.place_run = [&targets, &bends](const std::vector<int>& e, std::span<const Vec3> run) -> std::optional<Vec3> {
    if (e.size() != 2 || !targets.has_curve(e[0], e[1])) return std::nullopt;
    if (std::optional<Vec3> p = bends.bend_of_run(e[0], e[1], run)) return targets.project_to_curve(e[0], e[1], *p);
    return std::nullopt;
  };
  o.place = [&targets](const std::vector<int>& e, const Vec3& p) {
    if (e.size() == 1 && targets.has_surface(e[0])) return targets.project_to_surface(e[0], p);
    if (e.size() == 2 && targets.has_curve(e[0], e[1])) return targets.project_to_curve(e[0], e[1], p);
    return p;
  };
  return o;
}

/// The sheet of `after` that input sheet s became (through one of its surviving hexes).
Index image_of(Index s, const Sheets& S, const Quotient& q, const Sheets& after) {
  for (Index h : S.sheet_hexes[s]) {
    if (q.hex_map[h] == kNone) continue;
    for (int g = 0; g < 3; ++g)
      if (S.hex_sheet[h][g] == s) return after.hex_sheet[q.hex_map[h]][g];
  }
  return kNone;
}

std::string defect_line(const QuotientDefect& d) { return std::string(to_string(d.code)) + ": " + d.message; }

}  // namespace

Extracted extract_step(const BRep& model, const FundamentalStage& f, const std::vector<Inserted>& inserted,
                       const Projector& targets, const GenerateOptions& opt, Stages stages) {
  Extracted out;
  ExtractStage& R = out.stage;
  const HexMesh& m = f.fundamental;
  const FaceLabels& L = f.fundamental_labels;
  const Topology t = build_topology(m);
  const Sheets S = primal_sheets(m, t);
  std::vector<char> in_set(S.count(), 1);
  std::vector<Index> fun_ids;
  for (const Inserted& p : inserted) {
    fun_ids.push_back(S.hex_sheet[p.hex][p.group]);
    in_set[fun_ids.back()] = 0;
  }
  R.secondary = static_cast<int>(std::count(in_set.begin(), in_set.end(), 1));
  const BendPlacement bends(model);
  const ContractOptions co = placement(targets, bends);
  std::vector<std::string> kept_reason(S.count());
  Quotient q;
  for (int round = 1;; ++round) {
    std::vector<Index> set;
    for (Index s = 0; s < S.count(); ++s)
      if (in_set[s]) set.push_back(s);
    q = contract_sheets(m, L, t, S, set, co);
    std::vector<QuotientDefect> defects = quotient_defects(m, L, t, S, q);
    ExtractionRound rd;
    rd.contracted = static_cast<int>(set.size());
    rd.hexes = q.mesh.num_hexes();
    for (const QuotientDefect& d : defects) rd.defects.push_back({to_string(d.code), d.message});
    if (defects.empty()) {
      R.rounds.push_back(std::move(rd));
      say(opt, "step 5: contracted " + std::to_string(set.size()) + " secondary sheets at once: " +
                   std::to_string(q.mesh.num_hexes()) + " blocks, a valid hex mesh");
      break;
    }
    // Keep the secondary sheets at each defect.
    std::vector<std::vector<Index>> removed_at_class(q.classes);
    for (Index h = 0; h < m.num_hexes(); ++h)
      if (q.removed[h]) {
        std::set<Index> cs;
        for (Index n : m.hexes[h]) cs.insert(q.class_of[n]);
        for (Index c : cs) removed_at_class[c].push_back(h);
      }
    std::vector<Index> keep;
    for (const QuotientDefect& d : defects) {
      std::vector<Index> at = sheets_at(d, m, S, q, removed_at_class);
      if (at.empty() && d.classes.empty() && d.hexes.empty()) at = set;  // no location: keep them all
      for (Index s : at)
        if (in_set[s] && kept_reason[s].empty()) {
          kept_reason[s] = defect_line(d);
          keep.push_back(s);
        }
    }
    if (keep.empty() || round == kMaxRounds) {  // nothing located, or no end in sight: keep every one
      const std::string why = keep.empty() ? "its defects name no removed hex: " + defect_line(defects.front())
                                           : "still invalid after " + std::to_string(kMaxRounds) +
                                                 " rounds: " + defect_line(defects.front());
      for (Index s : set)
        if (kept_reason[s].empty()) {
          kept_reason[s] = "the quotient " + why;
          keep.push_back(s);
        }
    }
    for (Index s : keep) in_set[s] = 0;
    rd.kept = static_cast<int>(keep.size());
    say(opt, "step 5: contracting " + std::to_string(set.size()) + " secondary sheets leaves " +
                 std::to_string(defects.size()) + " defects (first: " + defect_line(defects.front()) + "); keeping " +
                 std::to_string(keep.size()) + " of them");
    R.rounds.push_back(std::move(rd));
  }
  R.extracted = R.rounds.back().contracted;
  out.quotient = std::move(q.mesh);
  out.labels = std::move(q.labels);

  // The kept sheets and the fun sheets as sheets of the block mesh; Def. 14 on it.
  FundamentalSummary bs = summarize_fundamental(out.quotient, out.labels);
  for (Index s = 0; s < S.count(); ++s)
    if (!kept_reason[s].empty())
      R.kept.push_back({image_of(s, S, q, bs.sheets), static_cast<Index>(S.sheet_hexes[s].size()), kept_reason[s]});
  std::vector<Index> fun_after;
  for (Index s : fun_ids) fun_after.push_back(image_of(s, S, q, bs.sheets));
  R.blocks_fundamental = bs.fundamental;
  R.block_violations = bs.violations;
  for (std::string& v : inserted_level_violations(bs, inserted, fun_after)) {
    R.block_violations.push_back(std::move(v));
    R.blocks_fundamental = false;
  }
  say(opt, "step 5: " + std::to_string(R.extracted) + " sheets extracted, " + std::to_string(R.kept.size()) +
               " secondary sheets kept; block mesh of " + std::to_string(out.quotient.num_hexes()) + " hexes" +
               (R.blocks_fundamental ? ", fundamental" : ", NOT fundamental"));
  R.blocks_quality_before_smoothing = summarize_quality(out.quotient);

  if (stages) {
    // Fig. 9e-i: the quotients of growing subsets of the extracted set (sheet id order); any
    // subset's quotient is defined, valid or not, and the report says which are valid.
    std::vector<Index> set;
    for (Index s = 0; s < S.count(); ++s)
      if (in_set[s]) set.push_back(s);
    const int parts = 3;
    for (int k = 1; k < parts; ++k) {
      std::span<const Index> sub(set.data(), set.size() * k / parts);
      Quotient qs = contract_sheets(m, L, t, S, sub, co);
      std::vector<QuotientDefect> ds = quotient_defects(m, L, t, S, qs, 1);
      const std::string name = "04_extract_" + std::to_string(k) + "_of_" + std::to_string(parts);
      R.subset_stages.push_back({name, static_cast<int>(sub.size()), ds.empty(),
                                 ds.empty() ? std::string() : defect_line(ds.front())});
      stages->push_back(hex_stage(name, qs.mesh, qs.labels));
    }
    stages->push_back(hex_stage("04_extracted", out.quotient, out.labels));
  }
  return out;
}

}  // namespace funsheet::generate::detail
