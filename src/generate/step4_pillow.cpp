// Step 4 (paper Sect. 3, item 4): "one-by-one, insert each fundamental sheet into M using the
// pillow operation" (Mitchell & Tautges 1995; ops/pillow.hpp), level 1, then 2, then 3; the
// result is checked against Def. 14, and each inserted sheet against the level it was
// inserted for.
#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>
#include <span>

#include "dual/sheets.hpp"
#include "fundamental/association.hpp"
#include "fundamental/fundamental.hpp"
#include "generate/steps.hpp"
#include "mesh/reference_hex.hpp"
#include "mesh/topology.hpp"
#include "mesh/union_find.hpp"
#include "ops/pillow.hpp"

namespace funsheet::generate::detail {
namespace {

/// After pillowing F (r: its result; m: the new mesh): the quads of F move to the outer
/// faces of the new hexes (their side hexes lose them); a new side face at an interior edge
/// (a, b) of F lies on every cut that has an odd number of faces at its twin edge (a', b') in
/// the side hexes: the cuts that ended on F there now continue through it, while a cut that
/// passes through (a', b') (two faces, a fold) needs no face across the layer. Side faces on
/// the boundary and the new inner faces lie on none.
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
        std::vector<Index> seen;  // the faces at (u, v), each once
        if (e != kNone)
          for (Index h : t.edge_hexes[e]) {
            if (h >= first) continue;  // a new hex: its faces are being decided
            for (int lf2 = 0; lf2 < 6; ++lf2) {
              int hits = 0;
              for (int c : ref::kFaces[lf2]) hits += m.hexes[h][c] == u || m.hexes[h][c] == v;
              const Index f = t.hex_faces[h][lf2];
              if (hits == 2 && std::find(seen.begin(), seen.end(), f) == seen.end()) {
                seen.push_back(f);
                mask ^= cf[h][lf2];
              }
            }
          }
      }
      cf[g][sf] = mask;
    }
  }
}



/// What pillowing one fun sheet gave: per edge-connected component of its quads (a new sheet
/// each), a hex of it and its edge group there; or the pillow's refusal, in one line.
struct SheetPillowed {
  std::vector<Inserted> inserted;
  std::string refused;
};

/// A fun sheet's quads, each from its side hex: its surfaces' boundary quads and its cuts'
/// quads (from the spec's side of each cut). A spec that names no quad of the mesh is an Error
/// (the plan is wrong, not the pillow).
///
/// The sheet is the sum modulo 2 of its parts: a quad that two of its cuts share is not on
/// it. Two cuts end on one curve (a notch's concave curve, where one plane's extension meets
/// another's): an earlier layer at that curve gives its side face to both, so that either can
/// still reach the curve alone (update_cut_faces); in a sheet made of both, the two meet at
/// the layer's inner edge and the shared face is not needed.
std::vector<HexFace> sheet_quads(const Working& w, const Topology& t, const FunSheetSpec& spec, const std::string& src) {
  const HexMesh& m = w.mesh;
  std::vector<HexFace> F = surface_quads(m, t, w.labels, spec.surfaces);
  if (!spec.surfaces.empty() && F.empty())
    throw Error(src + ": fun sheet " + spec.name + ": its surfaces have no boundary quad");
  struct Holder {
    int cut, index, side;  // the plan's cut id, its bit, the spec's side of it
  };
  std::vector<Index> cut_faces;                        // in the cuts' order, each once
  std::map<Index, std::vector<Holder>> holders;        // face -> the sheet's cuts that hold it
  for (const FunSheetSpec::CutSide& cs : spec.cuts) {
    auto it = w.cut_index.find(cs.cut);
    if (it == w.cut_index.end()) throw Error(src + ": fun sheet " + spec.name + " refers to unknown cut " + std::to_string(cs.cut));
    const int ci = it->second;
    bool any = false;
    for (Index f = 0; f < t.num_faces(); ++f) {
      const HexFace& q = t.face_hexes[f][0];
      if (!(w.cut_faces[q.hex][q.local] >> ci & 1)) continue;
      if (t.face_hexes[f][1].hex == kNone)
        throw Error(src + ": fun sheet " + spec.name + ": cut " + std::to_string(cs.cut) + " has a quad on the boundary");
      auto& h = holders[f];
      if (h.empty()) cut_faces.push_back(f);
      h.push_back({cs.cut, ci, cs.side});
      any = true;
    }
    if (!any) throw Error(src + ": fun sheet " + spec.name + ": cut " + std::to_string(cs.cut) + " has no quad in the mesh");
  }
  for (Index f : cut_faces) {
    const std::vector<Holder>& h = holders[f];
    if (h.size() % 2 == 0) continue;
    // The side from a holder that separates the face's two hexes. Where two cuts of the sheet
    // meet inside the solid (a bent sheet's fold), a hex beyond one cut's end has no
    // meaningful side of its plane; the other cut's tells.
    const auto& fh = t.face_hexes[f];
    const Holder* by = nullptr;
    for (const Holder& x : h)
      if (w.side[fh[0].hex][x.index] != w.side[fh[1].hex][x.index]) {
        by = &x;
        break;
      }
    if (!by) {
      Vec3 c{0, 0, 0};
      for (int k : ref::kFaces[fh[0].local]) c = c + m.nodes[m.hexes[fh[0].hex][k]] * 0.25;
      char at[96];
      std::snprintf(at, sizeof at, " (the quad at (%g, %g, %g))", c[0], c[1], c[2]);
      throw Error(src + ": fun sheet " + spec.name + ": both hexes at a quad of cut " + std::to_string(h[0].cut) +
                  " lie on one side of it" + at);
    }
    F.push_back(w.side[fh[0].hex][by->index] == by->side ? fh[0] : fh[1]);
  }
  if (F.empty()) throw Error(src + ": fun sheet " + spec.name + " has no quad to pillow along");
  return F;
}

/// Pillows one fun sheet along its quads (sheet_quads). Where they cross themselves (two of
/// its cuts through one another: crossing_free_parts), each part in turn, as its own sheet.
SheetPillowed pillow_fun_sheet(Working& w, const FunSheetSpec& spec, int index, const std::string& src) {
  HexMesh& m = w.mesh;
  const std::vector<std::vector<HexFace>> parts = [&] {
    const Topology t = build_topology(m);
    return crossing_free_parts(m, t, sheet_quads(w, t, spec, src));
  }();
  SheetPillowed out;
  for (const std::vector<HexFace>& F : parts) {
    PillowResult r = pillow(m, w.labels, F);
    if (!r.ok())
      return {{}, src + ": pillowing fun sheet " + spec.name + (parts.size() > 1 ? " (a part of it: it crosses itself)" : "") +
                      " was refused (" + to_string(r.refusal) + "): " + r.message};
    for (size_t k = 0; k < F.size(); ++k) w.side.push_back(w.side[F[k].hex]);
    update_cut_faces(w.cut_faces, m, F, r);
    // The components of F (quads joined by an edge), in the order of their first quad.
    UnionFind components(F.size());
    std::map<std::array<Index, 2>, Index> edge_quad;
    for (size_t k = 0; k < F.size(); ++k) {
      const auto& fc = ref::kFaces[F[k].local];
      const Hex& x = m.hexes[r.first_new_hex + static_cast<Index>(k)];  // the new hex keeps F's nodes
      for (int i = 0; i < 4; ++i) {
        std::array<Index, 2> e{x[fc[i]], x[fc[(i + 1) % 4]]};
        if (e[0] > e[1]) std::swap(e[0], e[1]);
        auto [it, fresh] = edge_quad.try_emplace(e, static_cast<Index>(k));
        if (!fresh) components.join(it->second, static_cast<Index>(k));
      }
    }
    for (size_t k = 0; k < F.size(); ++k)
      if (components.find(static_cast<Index>(k)) == static_cast<Index>(k))
        out.inserted.push_back({r.first_new_hex + static_cast<Index>(k), ref::face_axis(F[k].local), spec.level,
                                spec.name + (out.inserted.empty() ? "" : " part " + std::to_string(out.inserted.size() + 1)),
                                index});
  }
  return out;
}

}  // namespace

std::vector<std::string> inserted_level_violations(const FundamentalSummary& fs, const std::vector<Inserted>& inserted,
                                                   const std::vector<Index>& sheet_of_inserted) {
  const FunSheetLevels& levels = fs.sheet_levels;  // every level: a sheet may have several
  std::vector<std::string> out;
  for (size_t k = 0; k < inserted.size(); ++k) {
    const Index s = sheet_of_inserted[k];
    if (s == kNone) {
      out.push_back("inserted fun sheet " + inserted[k].name + " no longer exists");
      continue;
    }
    if (inserted[k].level == 0) continue;  // a planned sheet with no level (an axial cut's)
    bool has = false;
    const SheetLevels& lv = levels.sheets[s];
    for (int l : lv.levels()) has |= l == inserted[k].level;
    if (!has) {
      std::string got;
      for (int l : lv.levels()) got += (got.empty() ? "" : ", ") + std::to_string(l);
      out.push_back("inserted fun sheet " + inserted[k].name + " (sheet " + std::to_string(s) + ") is not level " +
                    std::to_string(inserted[k].level) + " (levels: " + (got.empty() ? std::string("none") : got) + ")");
    }
  }
  return out;
}

Pillowed pillow_step(Working w, const Plan& plan, const GenerateOptions& opt, const std::string& src, Stages stages) {
  std::vector<size_t> order(plan.sheets.size());
  std::iota(order.begin(), order.end(), 0);
  // Level 1, then 2, then 3, then the planned sheets without a level (level 0: axial cuts).
  auto rank = [&](size_t i) { return plan.sheets[i].level == 0 ? 4 : plan.sheets[i].level; };
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return rank(a) < rank(b); });
  Pillowed out;
  FundamentalStage& F = out.stage;
  int step = 0;
  for (size_t i : order) {
    const FunSheetSpec& spec = plan.sheets[i];
    if (spec.level < 0 || spec.level > 3)
      throw Error(src + ": fun sheet " + spec.name + " has level " + std::to_string(spec.level));
    SheetPillowed p = pillow_fun_sheet(w, spec, static_cast<int>(i), src);
    if (!p.refused.empty()) {  // step 4 stops: reported with the mesh so far
      F.fundamental = std::move(w.mesh);
      F.fundamental_labels = std::move(w.labels);
      F.stop = Stop::pillow_refused;
      F.failure = "step 4 stopped: " + p.refused;
      say(opt, F.failure);
      return out;
    }
    for (Inserted& x : p.inserted) out.inserted.push_back(std::move(x));
    if (spec.level == 0) ++F.planned;
    else ++F.inserted[spec.level - 1];
    ++step;
    say(opt, "step 4: pillowed " + (spec.level == 0 ? std::string("planned") : "level " + std::to_string(spec.level) + " fun") +
                 " sheet " + spec.name + " (" + std::to_string(w.mesh.num_hexes()) + " hexes)");
    if (stages) {
      char nm[32];
      std::snprintf(nm, sizeof nm, "03_pillow_%02d", step);
      std::vector<std::array<Index, 3>> fun;
      for (const Inserted& x : out.inserted) fun.push_back({x.hex, x.group, x.spec});
      stages->push_back(hex_stage(nm, w.mesh, w.labels, &fun));
    }
  }
  FundamentalSummary fs = summarize_fundamental(w.mesh, w.labels);
  F.is_fundamental = fs.fundamental;
  F.violations = fs.violations;
  F.fun_levels = fs.levels;
  std::vector<Index> ids;
  for (const Inserted& x : out.inserted) ids.push_back(fs.sheets.hex_sheet[x.hex][x.group]);
  for (std::string& v : inserted_level_violations(fs, out.inserted, ids)) {
    F.violations.push_back(std::move(v));
    F.is_fundamental = false;
  }
  say(opt, std::string("step 4: fundamental mesh of ") + std::to_string(w.mesh.num_hexes()) + " hexes: " +
               (F.is_fundamental ? "Def. 14 holds" : "NOT fundamental (" + std::to_string(F.violations.size()) + " violations)"));
  if (!F.is_fundamental) {
    F.stop = Stop::not_fundamental;
    F.failure = "the mesh after step 4 is not fundamental: " +
                (F.violations.empty() ? std::string("?") : F.violations.front());
  }
  F.fundamental = std::move(w.mesh);
  F.fundamental_labels = std::move(w.labels);
  return out;
}

}  // namespace funsheet::generate::detail
