// The generator, paper Sect. 3 steps 2-6 for a given plan (see generate.hpp).
#include "generate/generate.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <span>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <sstream>

#include "dual/sheets.hpp"
#include "fundamental/association.hpp"
#include "fundamental/fundamental.hpp"
#include "mesh/reference_hex.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"
#include "model/brep.hpp"
#include "ops/extract.hpp"
#include "ops/pillow.hpp"
#include "ops/projection.hpp"
#include "ops/refine.hpp"
#include "ops/smooth.hpp"
#include "classify/report.hpp"
#include "ops/tetgen.hpp"
#include "ops/thex.hpp"

namespace funsheet::generate {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void say(const GenerateOptions& o, const std::string& s) {
  if (o.progress) o.progress(s);
}

// ---- the side of each cut a hex lies on (decided once, on the THex mesh) ---------------

struct CutPlane {
  Vec3 n;
  double d = 0;
};

CutPlane cut_plane(const CutPolygon& c) {
  Vec3 n{0, 0, 0}, g{0, 0, 0};
  for (size_t i = 0; i < c.points.size(); ++i) {
    const Vec3& a = c.points[i];
    const Vec3& b = c.points[(i + 1) % c.points.size()];
    n += cross(a, b);
    g += a;
  }
  n = norm(c.normal) > 0 ? normalized(c.normal) : normalized(n);
  g = g / static_cast<double>(c.points.size());
  return {n, dot(n, g)};
}

Vec3 centroid(const HexMesh& m, Index h) {
  Vec3 c{0, 0, 0};
  for (Index v : m.hexes[h]) c += m.nodes[v];
  return c / 8.0;
}

// ---- stage meshes with their sheets and levels as cell data ------------------------------

io::Field int_field(std::string name, std::vector<double> v) {
  io::Field f;
  f.name = std::move(name);
  f.values = std::move(v);
  f.integer = true;
  return f;
}

/// `fun`: per inserted fun sheet (in insertion order) a (hex, edge group) of it; the cell
/// fields fun_sheet0..2 then give, per hex and group, the insertion index of the fun sheet
/// that sheet is (-1 for other sheets), so a figure can pick "the two level 3 sheets of
/// cut 0" (Fig. 16b) by what the generator inserted rather than by geometry.
StageMesh hex_stage(std::string name, const HexMesh& m, const FaceLabels& labels,
                    const std::vector<std::pair<Index, int>>* fun = nullptr) {
  StageMesh s;
  s.name = std::move(name);
  s.hexes = m;
  Topology t = build_topology(m);
  Sheets sh = primal_sheets(m, t);
  FundamentalSummary fs = summarize_fundamental(m, labels);
  std::vector<double> fun_of_sheet(sh.count(), -1);
  if (fun)
    for (size_t k = 0; k < fun->size(); ++k)
      fun_of_sheet[sh.hex_sheet[(*fun)[k].first][(*fun)[k].second]] = static_cast<double>(k);
  for (int g = 0; g < 3; ++g) {
    std::vector<double> id(m.hexes.size()), lev(m.hexes.size()), fs_id(m.hexes.size());
    for (size_t h = 0; h < m.hexes.size(); ++h) {
      id[h] = sh.hex_sheet[h][g];
      lev[h] = fs.level_mask[sh.hex_sheet[h][g]];  // as `check --vtk` writes level_g
      fs_id[h] = fun_of_sheet[sh.hex_sheet[h][g]];
    }
    s.fields.cell.push_back(int_field("sheet" + std::to_string(g), std::move(id)));
    s.fields.cell.push_back(int_field("level" + std::to_string(g), std::move(lev)));
    if (fun) s.fields.cell.push_back(int_field("fun_sheet" + std::to_string(g), std::move(fs_id)));
  }
  std::vector<double> sj(m.hexes.size());
  for (size_t h = 0; h < m.hexes.size(); ++h) sj[h] = scaled_jacobian(m, static_cast<Index>(h));
  s.fields.cell.push_back({"scaled_jacobian", std::move(sj), 1, false});
  return s;
}

// ---- step 2: TetGen on the PLC ----------------------------------------------------------

TetMesh tetrahedralize(const Plc& plc, const std::string& switches, const std::string& src) {
  funsheet::Plc in;
  in.points = plc.points;
  for (size_t t = 0; t < plc.triangles.size(); ++t) {
    in.facets.push_back({plc.triangles[t][0], plc.triangles[t][1], plc.triangles[t][2]});
    in.facet_markers.push_back(plc.markers[t] + 1);  // TetGen's 0 means "no marker"
  }
  TetgenOptions o;
  o.switches = switches;
  TetMesh tm;
  try {
    tm = tetrahedralize_plc(in, o);
  } catch (const Error& e) {
    throw Error(src + ": " + e.what() + " (switches pQ" + switches + ")");
  }
  for (int& tag : tm.triangle_tags) {
    if (tag <= 0) throw Error(src + ": TetGen returned a face on no PLC facet (switches pQ" + switches + ")");
    tag -= 1;
  }
  return tm;
}

// ---- step 4: which cuts each face lies on ------------------------------------------------
//
// FaceLabels hold one label per face, but where cuts cross along a line (e.g. two extension
// cuts and a cycle's cut through one concave curve, Fig. 17) a pillow along one of them adds
// at that line one face that joins the parts of BOTH other cuts: it lies on both. So the
// generator tracks the cuts of every face itself, as a bit set per (hex, local face), stored
// on both hexes of an interior face; the fun sheets' quad sets are read from it.

using CutMask = std::uint64_t;
using CutFaces = std::vector<std::array<CutMask, 6>>;
constexpr int kMaxCuts = 64;

CutFaces cut_faces_from_labels(const HexMesh& m, const FaceLabels& labels, const std::map<int, int>& cut_index) {
  CutFaces cf(m.hexes.size());
  for (size_t h = 0; h < m.hexes.size(); ++h)
    for (int k = 0; k < 6; ++k) {
      cf[h][k] = 0;
      const int l = labels[h][k];
      if (!is_cut_label(l)) continue;
      auto it = cut_index.find(l - kCutLabelBase);
      if (it != cut_index.end()) cf[h][k] = CutMask{1} << it->second;
    }
  return cf;
}

/// After pillowing F (r: its result; m: the new mesh): the quads of F move to the outer
/// faces of the new hexes (their side hexes lose them); a new side face at an interior edge
/// (a, b) of F lies on every cut of the faces at its twin edge (a', b') in the side hexes
/// (the cuts that crossed F there now continue through it); side faces on the boundary and
/// the new inner faces lie on none.
void update_cut_faces(CutFaces& cf, const HexMesh& m, std::span<const HexFace> F, const PillowResult& r) {
  const Index first = r.first_new_hex;
  cf.resize(m.hexes.size(), std::array<CutMask, 6>{0, 0, 0, 0, 0, 0});
  for (size_t k = 0; k < F.size(); ++k) {
    const Index g = first + static_cast<Index>(k);
    cf[g].fill(0);
    cf[g][F[k].local] = cf[F[k].hex][F[k].local];
    cf[F[k].hex][F[k].local] = 0;
  }
  const Topology t = build_topology(m);
  for (size_t k = 0; k < F.size(); ++k) {
    const Index g = first + static_cast<Index>(k);
    const int lf = F[k].local, a = ref::face_axis(lf);
    const auto& fc = ref::kFaces[lf];
    for (int i = 0; i < 4; ++i) {
      const int c0 = fc[i], c1 = fc[(i + 1) % 4];
      const int sf = [&] {
        auto ef = ref::edge_faces(ref::local_edge(c0, c1));
        return ef[0] == lf ? ef[1] : ef[0];
      }();
      CutMask mask = 0;
      if (!t.is_boundary_face[t.hex_faces[g][sf]]) {
        const Index u = m.hexes[g][ref::kCornerNeighbours[c0][a]], v = m.hexes[g][ref::kCornerNeighbours[c1][a]];
        const Index e = find_edge(m, t, u, v);
        if (e != kNone)
          for (Index h : t.edge_hexes[e]) {
            if (h >= first) continue;  // a new hex: its faces are being decided
            for (int lf2 = 0; lf2 < 6; ++lf2) {
              int hits = 0;
              for (int c : ref::kFaces[lf2]) hits += m.hexes[h][c] == u || m.hexes[h][c] == v;
              if (hits == 2) mask |= cf[h][lf2];
            }
          }
      }
      cf[g][sf] = mask;
    }
  }
}

// ---- step 4: one pillow ------------------------------------------------------------------

struct Pillowed {
  Index hex = kNone;  // a hex of the inserted sheet
  int group = 0;      // its edge group in that sheet
};

Pillowed pillow_fun_sheet(HexMesh& m, FaceLabels& labels, std::vector<std::vector<signed char>>& side,
                          CutFaces& cf, const std::map<int, int>& cut_index, const FunSheetSpec& spec,
                          const std::string& src) {
  Topology t = build_topology(m);
  std::vector<HexFace> F = surface_quads(m, t, labels, spec.surfaces);
  if (!spec.surfaces.empty() && F.empty())
    throw Error(src + ": fun sheet " + spec.name + ": its surfaces have no boundary quad");
  for (const FunSheetSpec::CutSide& cs : spec.cuts) {
    auto it = cut_index.find(cs.cut);
    if (it == cut_index.end()) throw Error(src + ": fun sheet " + spec.name + " refers to unknown cut " + std::to_string(cs.cut));
    const int ci = it->second;
    std::vector<Index> faces;
    for (Index f = 0; f < t.num_faces(); ++f) {
      const HexFace& q = t.face_hexes[f][0];
      if (cf[q.hex][q.local] >> ci & 1) faces.push_back(f);
    }
    if (faces.empty()) throw Error(src + ": fun sheet " + spec.name + ": cut " + std::to_string(cs.cut) + " has no quad in the mesh");
    for (Index f : faces) {
      const auto& fh = t.face_hexes[f];
      if (fh[1].hex == kNone)
        throw Error(src + ": fun sheet " + spec.name + ": cut " + std::to_string(cs.cut) + " has a quad on the boundary");
      int s0 = side[fh[0].hex][ci], s1 = side[fh[1].hex][ci];
      if (s0 == s1)
        throw Error(src + ": fun sheet " + spec.name + ": both hexes at a quad of cut " +
                    std::to_string(cs.cut) + " lie on one side of it");
      F.push_back(s0 == cs.side ? fh[0] : fh[1]);
    }
  }
  if (F.empty()) throw Error(src + ": fun sheet " + spec.name + " has no quad to pillow along");
  PillowResult r = pillow(m, labels, F);
  if (!r.ok())
    throw Error(src + ": pillowing fun sheet " + spec.name + " was refused (" + to_string(r.refusal) + "): " + r.message);
  for (size_t k = 0; k < F.size(); ++k) side.push_back(side[F[k].hex]);
  update_cut_faces(cf, m, F, r);
  return {r.first_new_hex, ref::face_axis(F[0].local)};
}

// ---- step 5: extraction with fun sheets protected by their role --------------------------

struct Candidate {
  std::vector<std::pair<Index, int>> where;  // (hex, edge group) of the sheet's hexes
};

Candidate candidate_of(const Sheets& sh, Index s) {
  Candidate c;
  for (Index h : sh.sheet_hexes[s])
    for (int g = 0; g < 3; ++g)
      if (sh.hex_sheet[h][g] == s) {
        c.where.push_back({h, g});
        break;
      }
  return c;
}

/// The sheet a candidate is now, after hexes moved (hex_map); kNone if all its hexes went.
Index current_sheet(Candidate& c, const Sheets& sh) {
  for (auto& [h, g] : c.where)
    if (h != kNone) return sh.hex_sheet[h][g];
  return kNone;
}

struct Extraction {
  std::string strategy;  // the run's order ("sheet id order", "lookahead", ...)
  HexMesh mesh;
  FaceLabels labels;
  int extracted = 0;
  int attempts = 0;
  std::vector<std::string> log;
  int secondary_left = 0;
};

bool role_kept(const FundamentalSummary& s, const std::array<int, 3>& required) {
  if (!s.fundamental) return false;
  for (int l = 0; l < 3; ++l)
    if (s.levels[l] < required[l]) return false;
  return true;
}

/// Tries to extract sheet s of (m, labels), whose topology and sheets are (t, sh): the result
/// is kept only if the mesh stays fundamental with the required number of sheets per level.
/// `dead` (if given) receives the secondary sheets then self-touching or self-intersecting.
/// Returns the refusal (empty when done, then m/labels/hex_map are updated).
std::string try_extract(HexMesh& m, FaceLabels& labels, const Topology& t, const Sheets& sh, Index s,
                        const std::array<int, 3>& required, std::vector<Index>* hex_map, int* dead = nullptr) {
  HexMesh m2 = m;
  FaceLabels l2 = labels;
  ExtractResult r = extract_sheet(m2, l2, t, sh, s);
  if (!r.ok()) return std::string(to_string(r.refusal)) + ": " + r.message;
  FundamentalSummary fs = summarize_fundamental(m2, l2);
  if (!fs.fundamental)
    return "def14: the mesh would not be fundamental (" +
           (fs.violations.empty() ? std::string("?") : fs.violations.front()) + ")";
  if (!role_kept(fs, required)) {
    std::ostringstream o;
    o << "role: fun sheets per level would be " << fs.levels[0] << "/" << fs.levels[1] << "/"
      << fs.levels[2] << ", need " << required[0] << "/" << required[1] << "/" << required[2];
    return o.str();
  }
  m = std::move(m2);
  labels = std::move(l2);
  if (hex_map) *hex_map = std::move(r.hex_map);
  if (dead) *dead = fs.dead_secondary;
  return "";
}

/// The log line of one accepted extraction.
std::string extraction_line(size_t hexes, bool fun) {
  return "sheet of " + std::to_string(hexes) + " hexes" + (fun ? " (a fun sheet; a parallel sheet took its role)" : "");
}

/// The state an extraction step starts from: the mesh's topology, sheets, Def. 14 summary,
/// and its sheets split into secondary ones and fun ones.
struct Step {
  Topology t;
  Sheets sh;
  FundamentalSummary fs;
  std::vector<Index> secondary, fun;
};
Step step_of(const HexMesh& m, const FaceLabels& labels) {
  Step st;
  st.t = build_topology(m);
  st.sh = primal_sheets(m, st.t);
  st.fs = summarize_fundamental(m, labels);
  for (Index s = 0; s < st.sh.count(); ++s) (st.fs.fun[s] ? st.fun : st.secondary).push_back(s);
  return st;
}

/// One greedy run: passes over the secondary sheets (in `order`'s ranking), then, when none
/// goes, over the fun sheets (a fun sheet may go when a parallel twin takes its role).
Extraction extract_run(HexMesh m, FaceLabels labels, const std::array<int, 3>& required,
                       int order, const GenerateOptions& opt) {
  Extraction ex;
  std::mt19937 rng(static_cast<unsigned>(order));
  for (;;) {
    Step st = step_of(m, labels);
    const Topology& t = st.t;
    const Sheets& sh = st.sh;
    std::vector<Index>& secondary = st.secondary;
    std::vector<Index>& fun = st.fun;
    ex.secondary_left = static_cast<int>(secondary.size());
    if (secondary.empty()) break;
    auto rank = [&](std::vector<Index>& v) {
      if (order == 0) return;  // id order
      if (order == 1) {        // largest first
        std::stable_sort(v.begin(), v.end(), [&](Index a, Index b) {
          return sh.sheet_hexes[a].size() > sh.sheet_hexes[b].size();
        });
        return;
      }
      if (order == 2) {  // smallest first
        std::stable_sort(v.begin(), v.end(), [&](Index a, Index b) {
          return sh.sheet_hexes[a].size() < sh.sheet_hexes[b].size();
        });
        return;
      }
      std::shuffle(v.begin(), v.end(), rng);
    };
    rank(secondary);
    rank(fun);
    bool progress = false;
    for (const std::vector<Index>* pool : {&secondary, &fun}) {
      std::vector<Candidate> cands;
      for (Index s : *pool) cands.push_back(candidate_of(sh, s));
      Topology curt = t;
      Sheets cur = sh;
      for (Candidate& c : cands) {
        Index s = current_sheet(c, cur);
        if (s == kNone) continue;
        Index size = static_cast<Index>(cur.sheet_hexes[s].size());
        std::vector<Index> hex_map;
        ++ex.attempts;
        if (!try_extract(m, labels, curt, cur, s, required, &hex_map).empty()) continue;
        ++ex.extracted;
        progress = true;
        ex.log.push_back(extraction_line(size, pool == &fun));
        for (Candidate& o : cands)
          for (auto& w : o.where)
            if (w.first != kNone) w.first = hex_map[w.first];
        curt = build_topology(m);
        cur = primal_sheets(m, curt);
      }
      if (progress) break;  // back to the secondary sheets of the new mesh
    }
    if (!progress) break;
  }
  ex.mesh = std::move(m);
  ex.labels = std::move(labels);
  return ex;
}

/// A run with one step of lookahead: at each step the candidates (largest sheet first, then
/// by id) are extracted on a copy, and the first that leaves no more dead secondary sheets
/// (self-intersecting or self-touching: extraction merges nodes, so no later extraction
/// takes them) than there are now is kept; when every candidate adds some, the one adding
/// the fewest. Costs up to one trial extraction per candidate and step; used when the plain
/// order gets stuck. Fun sheets are candidates only when no secondary sheet can go.
Extraction extract_lookahead(HexMesh m, FaceLabels labels, const std::array<int, 3>& required) {
  Extraction ex;
  for (;;) {
    Step st = step_of(m, labels);
    const Topology& t = st.t;
    const Sheets& sh = st.sh;
    const FundamentalSummary& fs = st.fs;
    std::vector<Index>& secondary = st.secondary;
    std::vector<Index>& fun = st.fun;
    ex.secondary_left = static_cast<int>(secondary.size());
    if (secondary.empty()) break;
    auto larger = [&](Index a, Index b) { return sh.sheet_hexes[a].size() > sh.sheet_hexes[b].size(); };
    std::stable_sort(secondary.begin(), secondary.end(), larger);
    std::stable_sort(fun.begin(), fun.end(), larger);
    bool progress = false;
    for (const std::vector<Index>* pool : {&secondary, &fun}) {
      struct Best {
        int dead = std::numeric_limits<int>::max();
        HexMesh mesh;
        FaceLabels labels;
      } best;
      Index chosen = kNone;
      for (Index s : *pool) {
        HexMesh m2 = m;
        FaceLabels l2 = labels;
        int dead = 0;
        ++ex.attempts;
        if (!try_extract(m2, l2, t, sh, s, required, nullptr, &dead).empty()) continue;
        if (dead < best.dead) {
          best = {dead, std::move(m2), std::move(l2)};
          chosen = s;
        }
        if (dead <= fs.dead_secondary) break;  // nothing better exists
      }
      if (chosen == kNone) continue;
      ex.log.push_back(extraction_line(sh.sheet_hexes[chosen].size(), pool == &fun));
      ++ex.extracted;
      m = std::move(best.mesh);
      labels = std::move(best.labels);
      progress = true;
      break;
    }
    if (!progress) break;
  }
  ex.mesh = std::move(m);
  ex.labels = std::move(labels);
  return ex;
}

/// Two-sided Hausdorff distance between the mesh's boundary and the model's surfaces,
/// sampled: every boundary node and quad centre to the nearest model surface, and samples
/// of every model polygon (corners, edge midpoints, a barycentric grid of its triangles) to
/// the nearest boundary quad.
double hausdorff_to_model(const HexMesh& m, const FaceLabels& labels, const BRep& model, const Projector& targets) {
  Topology t = build_topology(m);
  double d = 0;
  std::vector<int> surfaces;
  for (size_t s = 0; s < model.surfaces.size(); ++s)
    if (targets.has_surface(static_cast<int>(s))) surfaces.push_back(static_cast<int>(s));
  auto to_model = [&](const Vec3& p) {
    double best = std::numeric_limits<double>::infinity();
    for (int s : surfaces) best = std::min(best, norm(targets.project_to_surface(s, p) - p));
    return best;
  };
  std::vector<char> seen(m.nodes.size(), 0);
  std::set<int> mesh_labels;
  for (Index f : t.boundary_faces) {
    const HexFace& hf = t.face_hexes[f][0];
    mesh_labels.insert(labels[hf.hex][hf.local]);
    Vec3 c{0, 0, 0};
    for (Index v : t.faces[f]) {
      c += m.nodes[v] / 4.0;
      if (!seen[v]) {
        seen[v] = 1;
        d = std::max(d, to_model(m.nodes[v]));
      }
    }
    d = std::max(d, to_model(c));
  }
  Projector mesh_targets = Projector::from_mesh(m, t, labels);
  auto to_mesh = [&](const Vec3& p) {
    double best = std::numeric_limits<double>::infinity();
    for (int l : mesh_labels)
      if (mesh_targets.has_surface(l)) best = std::min(best, norm(mesh_targets.project_to_surface(l, p) - p));
    return best;
  };
  for (size_t pi = 0; pi < model.polygons.size(); ++pi) {
    std::vector<Vec3> poly;
    for (Index v : model.polygons[pi]) poly.push_back(model.points[v]);
    Vec3 n{0, 0, 0};
    for (size_t i = 0; i < poly.size(); ++i) n += cross(poly[i], poly[(i + 1) % poly.size()]);
    for (const auto& tri : triangulate_polygon(poly, n)) {
      const Vec3 &a = poly[tri[0]], &b = poly[tri[1]], &c = poly[tri[2]];
      const int N = 4;
      for (int i = 0; i <= N; ++i)
        for (int j = 0; i + j <= N; ++j) {
          double u = double(i) / N, v = double(j) / N;
          d = std::max(d, to_mesh(a + (b - a) * u + (c - a) * v));
        }
    }
  }
  return d;
}

}  // namespace

// ---- checks ------------------------------------------------------------------------------

FundamentalSummary summarize_fundamental(const HexMesh& mesh, const FaceLabels& labels) {
  FundamentalSummary out;
  Topology t = build_topology(mesh);
  Sheets sh = primal_sheets(mesh, t);
  Chords ch = primal_chords(mesh, t, sh);
  Association a = association_from_labels(mesh, t, labels);
  MeshOnModel g(mesh, t, sh, ch, a);
  FundamentalReport rep = is_fundamental(g);
  out.fundamental = rep.fundamental;
  out.fun.assign(sh.count(), 0);
  out.lowest_level.assign(sh.count(), 0);
  out.level_mask.assign(sh.count(), 0);
  for (Index s = 0; s < sh.count(); ++s) {
    const SheetLevels& l = rep.levels.sheets[s];
    if (!l.level1.empty()) ++out.levels[0];
    if (!l.level2.empty()) ++out.levels[1];
    if (!l.level3.empty()) ++out.levels[2];
    out.fun[s] = l.fun();
    out.lowest_level[s] = !l.level1.empty() ? 1 : !l.level2.empty() ? 2 : !l.level3.empty() ? 3 : 0;
    out.level_mask[s] = (l.level1.empty() ? 0 : 1) | (l.level2.empty() ? 0 : 2) | (l.level3.empty() ? 0 : 4);
    if (!out.fun[s] && (sh.self_intersecting[s] || sh.self_touching[s])) ++out.dead_secondary;
  }
  for (const Violation& v : rep.violations) out.violations.push_back(v.definition + ", " + v.entity + ": " + v.reason);
  return out;
}

std::string tetgen_switches(const GenerateOptions& opt) {
  // Coarse by default: boundary and cuts preserved (Y), no quality bound. A quality or
  // volume bound lets TetGen split the facets too (Y would make it ignore the bounds).
  std::ostringstream s;
  if (opt.tet_quality <= 0 && opt.max_volume <= 0) return "Y";
  if (opt.tet_quality > 0) s << "q" << opt.tet_quality;
  if (opt.max_volume > 0) s << "a" << opt.max_volume;
  return s.str();
}

GenerateResult generate_from_plan(const BRep& model, const Plan& plan, const GenerateOptions& opt) {
  const std::string src = model.source.empty() ? std::string("model") : model.source;
  if (opt.refine < 1) throw Error(src + ": --refine must be at least 1");
  GenerateResult R;
  std::map<int, int> cut_index;
  std::vector<CutPlane> planes;
  for (const CutPolygon& c : plan.cuts)  // a cut's side: its first polygon's plane
    if (cut_index.emplace(c.id, static_cast<int>(planes.size())).second) planes.push_back(cut_plane(c));

  // Step 2: PLC and TetGen.
  auto t0 = Clock::now();
  R.plc = build_plc(model, plan.cuts);
  R.tetgen_switches = tetgen_switches(opt);
  TetMesh tm = tetrahedralize(R.plc, R.tetgen_switches, src);
  R.tets = static_cast<Index>(tm.tets.size());
  {
    std::set<int> seen(tm.triangle_tags.begin(), tm.triangle_tags.end());
    for (const CutPolygon& c : plan.cuts)
      if (!seen.count(cut_label(c.id)))
        throw Error(src + ": cut " + std::to_string(c.id) + " has no triangle in TetGen's mesh");
  }
  R.timings_s.push_back({"tetrahedralize", seconds_since(t0)});
  say(opt, "step 2: PLC of " + std::to_string(R.plc.triangles.size()) + " triangles (" +
               std::to_string(plan.cuts.size()) + " cuts, " + std::to_string(R.plc.intersection_points) +
               " intersection points); TetGen -pQ" + R.tetgen_switches + ": " + std::to_string(R.tets) + " tets");
  if (opt.keep_stages) {
    StageMesh s;
    s.name = "01_tets";
    s.is_tet = true;
    s.tets = tm;
    R.stages.push_back(std::move(s));
  }

  // Step 3: THex with labels.
  t0 = Clock::now();
  ThexOptions to;
  to.default_boundary_label = kNoLabel;
  ThexResult th = thex(tm, to);
  HexMesh m = std::move(th.mesh);
  FaceLabels labels = std::move(th.labels);
  {
    Topology t = build_topology(m);
    for (Index f : t.boundary_faces) {
      const HexFace& hf = t.face_hexes[f][0];
      if (labels[hf.hex][hf.local] == kNoLabel || is_cut_label(labels[hf.hex][hf.local]))
        throw Error(src + ": THex boundary face " + std::to_string(f) + " has no model surface label");
    }
  }
  R.thex_hexes = m.num_hexes();
  std::vector<std::vector<signed char>> side(m.hexes.size(), std::vector<signed char>(planes.size(), 0));
  for (Index h = 0; h < m.num_hexes(); ++h) {
    Vec3 c = centroid(m, h);
    for (size_t k = 0; k < planes.size(); ++k) side[h][k] = dot(planes[k].n, c) >= planes[k].d ? 1 : -1;
  }
  if (planes.size() > static_cast<size_t>(kMaxCuts))
    throw Error(src + ": " + std::to_string(planes.size()) + " cuts, more than the " + std::to_string(kMaxCuts) +
                " the generator tracks");
  CutFaces cuts_of_faces = cut_faces_from_labels(m, labels, cut_index);
  R.timings_s.push_back({"thex", seconds_since(t0)});
  say(opt, "step 3: THex: " + std::to_string(m.num_hexes()) + " hexes");
  if (opt.keep_stages) R.stages.push_back(hex_stage("02_thex", m, labels));

  // Step 4: pillow every fun sheet, level 1, then 2, then 3; then Def. 14.
  t0 = Clock::now();
  std::vector<size_t> order(plan.sheets.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return plan.sheets[a].level < plan.sheets[b].level; });
  std::vector<Pillowed> inserted;
  int step = 0;
  for (size_t i : order) {
    const FunSheetSpec& spec = plan.sheets[i];
    if (spec.level < 1 || spec.level > 3)
      throw Error(src + ": fun sheet " + spec.name + " has level " + std::to_string(spec.level));
    try {
      inserted.push_back(pillow_fun_sheet(m, labels, side, cuts_of_faces, cut_index, spec, src));
    } catch (const Error& e) {  // step 4 stops: reported with the mesh so far
      R.fundamental = m;
      R.fundamental_labels = labels;
      R.failure = std::string("step 4 stopped: ") + e.what();
      R.timings_s.push_back({"pillow", seconds_since(t0)});
      say(opt, R.failure);
      return R;
    }
    ++R.inserted[spec.level - 1];
    ++step;
    say(opt, "step 4: pillowed level " + std::to_string(spec.level) + " fun sheet " + spec.name + " (" +
                 std::to_string(m.num_hexes()) + " hexes)");
    if (opt.keep_stages) {
      char nm[32];
      std::snprintf(nm, sizeof nm, "03_pillow_%02d", step);
      std::vector<std::pair<Index, int>> fun;
      for (const Pillowed& p : inserted) fun.push_back({p.hex, p.group});
      R.stages.push_back(hex_stage(nm, m, labels, &fun));
    }
  }
  FundamentalSummary fs = summarize_fundamental(m, labels);
  R.fundamental = m;
  R.fundamental_labels = labels;
  R.is_fundamental = fs.fundamental;
  R.violations = fs.violations;
  R.fun_levels = fs.levels;
  {  // each inserted sheet has the level it was inserted for
    // (summarize_fundamental's lowest level is not enough for a sheet with several levels)
    Topology t = build_topology(m);
    Sheets sh = primal_sheets(m, t);
    Chords ch = primal_chords(m, t, sh);
    Association a = association_from_labels(m, t, labels);
    MeshOnModel g(m, t, sh, ch, a);
    FunSheetLevels levels = fun_sheet_levels(g);
    for (size_t k = 0; k < inserted.size(); ++k) {
      const FunSheetSpec& spec = plan.sheets[order[k]];
      Index s = sh.hex_sheet[inserted[k].hex][inserted[k].group];
      bool has = false;
      const SheetLevels& lv = levels.sheets[s];
      for (int l : lv.levels()) has |= l == spec.level;
      if (!has) {
        std::string got;
        for (int l : lv.levels()) got += (got.empty() ? "" : ", ") + std::to_string(l);
        R.violations.push_back("inserted fun sheet " + spec.name + " (sheet " + std::to_string(s) +
                               ") is not level " + std::to_string(spec.level) + " (levels: " +
                               (got.empty() ? std::string("none") : got) + ")");
        R.is_fundamental = false;
      }
    }
  }
  R.timings_s.push_back({"pillow", seconds_since(t0)});
  say(opt, std::string("step 4: fundamental mesh of ") + std::to_string(m.num_hexes()) + " hexes: " +
               (R.is_fundamental ? "Def. 14 holds" : "NOT fundamental (" + std::to_string(R.violations.size()) + " violations)"));
  if (!R.is_fundamental) {
    R.failure = "the mesh after step 4 is not fundamental: " +
                (R.violations.empty() ? std::string("?") : R.violations.front());
    return R;
  }

  // Step 5: extraction, with restarts over other orders while secondary sheets stay.
  t0 = Clock::now();
  std::array<int, 3> required;
  for (int l = 0; l < 3; ++l) required[l] = std::min(R.inserted[l], R.fun_levels[l]);
  // Runs: 0 sheet-id order; 1 one-step lookahead (extract_lookahead); 2 largest first;
  // 3 smallest first; then seeded shuffles. Restarts stop at the first run that leaves no
  // secondary sheet, or after three runs in a row that do not improve on the best.
  Extraction best;
  bool have = false;
  int attempts = 0, stale = 0;
  std::vector<std::string> runs;
  for (int run = 0; run <= opt.extraction_restarts && stale < 3; ++run) {
    static const char* const names[] = {"sheet id order", "lookahead", "largest first", "smallest first"};
    const std::string name = run < 4 ? names[run] : "shuffle " + std::to_string(run - 1);
    Extraction ex = run == 1 ? extract_lookahead(m, labels, required)
                             : extract_run(m, labels, required, run == 0 ? 0 : run - 1, opt);
    ex.strategy = name;
    runs.push_back(name + ": " + std::to_string(ex.extracted) + " extracted, " + std::to_string(ex.secondary_left) +
                   " secondary sheets stay");
    attempts += ex.attempts;
    say(opt, "step 5: run " + std::to_string(run) + " (" + name + "): " + std::to_string(ex.extracted) + " extracted, " +
                 std::to_string(ex.secondary_left) + " secondary sheets stay (" + std::to_string(ex.mesh.num_hexes()) +
                 " hexes)");
    bool better = !have || ex.secondary_left < best.secondary_left ||
                  (ex.secondary_left == best.secondary_left && ex.mesh.num_hexes() < best.mesh.num_hexes());
    stale = better ? 0 : stale + 1;
    if (better) {
      best = std::move(ex);
      have = true;
    }
    if (best.secondary_left == 0) break;
  }
  best.attempts = attempts;
  R.extracted = best.extracted;
  R.extraction_attempts = best.attempts;
  R.extraction_log = best.log;
  R.extraction_strategy = best.strategy;
  R.extraction_runs = runs;
  R.blocks = std::move(best.mesh);
  R.block_labels = std::move(best.labels);
  {  // every sheet that stays secondary, with the reason it cannot go
    Topology t = build_topology(R.blocks);
    Sheets sh = primal_sheets(R.blocks, t);
    FundamentalSummary bs = summarize_fundamental(R.blocks, R.block_labels);
    R.blocks_fundamental = bs.fundamental;
    R.block_violations = bs.violations;
    for (Index s = 0; s < sh.count(); ++s) {
      if (bs.fun[s]) continue;
      HexMesh mm = R.blocks;
      FaceLabels ll = R.block_labels;
      std::string why = try_extract(mm, ll, t, sh, s, required, nullptr);
      if (why.empty()) why = "extractable alone, but every order tried stopped before it";
      R.kept.push_back({s, static_cast<Index>(sh.sheet_hexes[s].size()), why});
    }
  }
  R.timings_s.push_back({"extract", seconds_since(t0)});
  say(opt, "step 5: " + std::to_string(R.extracted) + " sheets extracted, " + std::to_string(R.kept.size()) +
               " secondary sheets kept; block mesh of " + std::to_string(R.blocks.num_hexes()) + " hexes");
  R.blocks_quality_before_smoothing = summarize_quality(R.blocks);
  if (opt.keep_stages) R.stages.push_back(hex_stage("04_extracted", R.blocks, R.block_labels));

  // Step 6: untangle/smooth the blocks on the model, refine each block, smooth again.
  t0 = Clock::now();
  Projector targets = Projector::from_brep(model);
  SmoothOptions so;
  so.iterations = opt.smooth_iterations;
  SmoothReport sr = smooth(R.blocks, R.block_labels, targets, so);
  R.smooth_sweeps_blocks = sr.sweeps;
  R.blocks_quality = summarize_quality(R.blocks);
  R.timings_s.push_back({"smooth_blocks", seconds_since(t0)});
  say(opt, "step 6: block mesh smoothed on the model: min scaled Jacobian " +
               std::to_string(R.blocks_quality_before_smoothing.min_scaled_jacobian) + " -> " +
               std::to_string(R.blocks_quality.min_scaled_jacobian) + ", " + std::to_string(R.blocks_quality.inverted) +
               " inverted");
  if (opt.keep_stages) R.stages.push_back(hex_stage("05_blocks", R.blocks, R.block_labels));
  t0 = Clock::now();
  Refined rf = refine(R.blocks, R.block_labels, opt.refine);
  R.refined = std::move(rf.mesh);
  R.refined_labels = std::move(rf.labels);
  // The refined mesh is the trilinear split of smoothed blocks: a few sweeps suffice.
  SmoothOptions so2 = so;
  so2.iterations = std::min(so.iterations, opt.smooth_iterations_refined);
  SmoothReport sr2 = smooth(R.refined, R.refined_labels, targets, so2);
  R.smooth_sweeps_refined = sr2.sweeps;
  R.refined_quality = summarize_quality(R.refined);
  R.timings_s.push_back({"refine_smooth", seconds_since(t0)});
  t0 = Clock::now();
  R.hausdorff = hausdorff_to_model(R.refined, R.refined_labels, model, targets);
  R.timings_s.push_back({"hausdorff", seconds_since(t0)});
  say(opt, "step 6: refined x" + std::to_string(opt.refine) + ": " + std::to_string(R.refined.num_hexes()) +
               " hexes, min scaled Jacobian " + std::to_string(R.refined_quality.min_scaled_jacobian) + ", mean " +
               std::to_string(R.refined_quality.mean_scaled_jacobian) + ", Hausdorff " + std::to_string(R.hausdorff));
  if (opt.keep_stages) R.stages.push_back(hex_stage("06_refined", R.refined, R.refined_labels));
  return R;
}

// ---- step 1: the classification as a plan --------------------------------------------------

Plan plan_from_classification(const BRep& model, const classify::Classification& c) {
  const std::string src = model.source.empty() ? std::string("model") : model.source;
  Plan plan;
  plan.classification = classify::report_json(model, c, false);
  if (!c.valid) {
    std::string why = c.options.solver == classify::Solver::greedy ? c.greedy.failure : "no valid assignment";
    throw Error(src + ": classification failed: " + (why.empty() ? std::string("invalid vertices remain") : why));
  }
  const classify::Decomposition& d = c.decomposition;
  if (!d.problems.empty()) throw Error(src + ": classification failed: " + d.problems.front());
  for (size_t k = 0; k < d.cuts.size(); ++k) {
    const classify::Cut& cut = d.cuts[k];
    if (!cut.problem.empty()) throw Error(src + ": cut " + std::to_string(k) + ": " + cut.problem);
    for (const auto& poly : cut.polygons) plan.cuts.push_back({poly, static_cast<int>(k), cut.normal});
  }
  for (size_t i = 0; i < d.fun_sheets.size(); ++i) {
    const classify::FunSheet& f = d.fun_sheets[i];
    FunSheetSpec s;
    s.level = f.level;
    s.surfaces = f.surfaces;
    int side = f.side == "-" ? -1 : 1;
    if (f.side == "inside") side = -1;  // a surface's extension: continued on its "-" side
    else if (f.side != "+" && f.side != "-")
      throw Error(src + ": fun sheet " + std::to_string(i) + " has an unknown side '" + f.side + "'");
    for (int k : f.cuts) s.cuts.push_back({k, side});
    std::ostringstream nm;
    nm << "L" << f.level << "#" << i << "{";
    for (size_t j = 0; j < f.surfaces.size(); ++j) nm << (j ? "," : "") << "s" << f.surfaces[j];
    for (size_t j = 0; j < f.cuts.size(); ++j) nm << ((j || !f.surfaces.empty()) ? "," : "") << "cut" << f.cuts[j];
    nm << "}" << (f.side == "inside" ? "" : f.side);
    s.name = nm.str();
    plan.sheets.push_back(std::move(s));
  }
  return plan;
}

GenerateResult generate(const BRep& model, const classify::ClassifyOptions& copt, const GenerateOptions& opt,
                        Plan* plan_out) {
  auto t0 = Clock::now();
  classify::Classification c = classify::classify(model, copt);
  Plan plan = plan_from_classification(model, c);
  double tc = seconds_since(t0);
  if (opt.progress)
    opt.progress("step 1: classified; " + std::to_string(plan.cuts.size()) + " cut polygons, " +
                 std::to_string(plan.sheets.size()) + " fun sheets to insert");
  GenerateResult r = generate_from_plan(model, plan, opt);
  r.timings_s.insert(r.timings_s.begin(), {"classify", tc});
  if (plan_out) *plan_out = std::move(plan);
  return r;
}

// ---- report.json --------------------------------------------------------------------------

namespace {
nlohmann::json quality_json(const QualitySummary& q) {
  return {{"hexes", q.hexes},
          {"min_scaled_jacobian", q.min_scaled_jacobian},
          {"mean_scaled_jacobian", q.mean_scaled_jacobian},
          {"max_scaled_jacobian", q.max_scaled_jacobian},
          {"inverted", q.inverted}};
}
}  // namespace

std::string result_status(const GenerateResult& r) {
  if (!r.failure.empty()) return r.failure.rfind("step 4 stopped", 0) == 0 ? "pillow_refused" : "not_fundamental";
  if (!r.blocks_fundamental) return "not_fundamental";
  if (r.blocks_quality.inverted > 0 || r.blocks_quality.min_scaled_jacobian <= 0 || r.refined_quality.inverted > 0 ||
      r.refined_quality.min_scaled_jacobian <= 0)
    return "inverted";
  if (!r.kept.empty()) return "kept_sheets";
  return "ok";
}

nlohmann::json make_report(const Plan& plan, const GenerateResult& r, const GenerateOptions& opt) {
  using nlohmann::json;
  json j;
  j["classification"] = plan.classification;
  j["status"] = result_status(r);
  if (!r.failure.empty()) j["failure"] = r.failure;
  json cuts = json::array();
  for (const CutPolygon& c : plan.cuts) {
    json pts = json::array();
    for (const Vec3& p : c.points) pts.push_back({p.x, p.y, p.z});
    cuts.push_back({{"id", c.id}, {"label", cut_label(c.id)}, {"points", pts}});
  }
  j["cuts"] = cuts;
  json sheets = json::array();
  for (const FunSheetSpec& s : plan.sheets) {
    json cs = json::array();
    for (auto& c : s.cuts) cs.push_back({{"cut", c.cut}, {"side", c.side}});
    sheets.push_back({{"name", s.name}, {"level", s.level}, {"surfaces", s.surfaces}, {"cuts", cs}});
  }
  j["fun_sheets"] = {{"level1", r.inserted[0]}, {"level2", r.inserted[1]}, {"level3", r.inserted[2]},
                     {"inserted", sheets}};
  j["plc"] = {{"triangles", r.plc.triangles.size()},
              {"points", r.plc.points.size()},
              {"intersection_points", r.plc.intersection_points}};
  j["tets"] = {{"count", r.tets}, {"tetgen_switches", "pQ" + r.tetgen_switches}};
  j["thex"] = {{"hexes", r.thex_hexes}};
  j["fundamental_mesh"] = {{"hexes", r.fundamental.num_hexes()},
                           {"fundamental", r.is_fundamental},
                           {"sheets_per_level", {{"level1", r.fun_levels[0]}, {"level2", r.fun_levels[1]}, {"level3", r.fun_levels[2]}}},
                           {"violations", r.violations}};
  if (r.failure.empty()) {
    json kept = json::array();
    for (const KeptSheet& k : r.kept) kept.push_back({{"sheet", k.sheet}, {"hexes", k.hexes}, {"reason", k.reason}});
    j["extraction"] = {{"extracted", r.extracted}, {"attempts", r.extraction_attempts}, {"kept", kept}, {"log", r.extraction_log},
                       {"strategy", r.extraction_strategy}, {"runs", r.extraction_runs}};
    j["blocks"] = r.blocks.num_hexes();
    j["block_mesh"] = {{"fundamental", r.blocks_fundamental},
                       {"violations", r.block_violations},
                       {"min_scaled_jacobian", r.blocks_quality.min_scaled_jacobian},
                       {"mean_scaled_jacobian", r.blocks_quality.mean_scaled_jacobian},
                       {"inverted", r.blocks_quality.inverted},
                       {"before_smoothing", quality_json(r.blocks_quality_before_smoothing)}};
    j["refined"] = {{"k", opt.refine},
                    {"hexes", r.refined.num_hexes()},
                    {"min_scaled_jacobian", r.refined_quality.min_scaled_jacobian},
                    {"mean_scaled_jacobian", r.refined_quality.mean_scaled_jacobian},
                    {"inverted", r.refined_quality.inverted},
                    {"hausdorff", r.hausdorff}};
  }
  json t = json::object();
  double total = 0;
  for (auto& [k, v] : r.timings_s) {
    t[k] = v;
    total += v;
  }
  t["total"] = total;
  j["timings_s"] = t;
  return j;
}

}  // namespace funsheet::generate
