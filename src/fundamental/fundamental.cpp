// Defs. 9-14 of the paper as checkers; see spec/DEFINITIONS.md for the formalisation.
#include "fundamental/fundamental.hpp"

#include <algorithm>
#include <bit>
#include <functional>
#include <map>

#include "mesh/reference_hex.hpp"

namespace funsheet {

namespace {

std::string id_list(const std::vector<Index>& v, size_t max = 6) {
  std::string s;
  for (size_t i = 0; i < v.size() && i < max; ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  if (v.size() > max) s += ", ... (" + std::to_string(v.size()) + " in all)";
  return s;
}

/// Per distinct hex of a (hex, local face) list, the mask of required directions computed by
/// `required(hex, local) -> mask`, OR-ed over the hex's entries.
template <class F>
std::vector<std::pair<Index, unsigned>> required_masks(const std::vector<HexFace>& hf, F required) {
  std::map<Index, unsigned> m;
  for (const HexFace& x : hf) m[x.hex] |= required(x.hex, x.local);
  return {m.begin(), m.end()};
}

/// The local check shared by Defs. 9 and 10: for every hex, the set of directions through
/// which it lies in X (`in_x(h) -> mask`) must be exactly one direction, the required one.
LocalCheck check_once_the_right_way(const std::vector<std::pair<Index, unsigned>>& req,
                                    const std::function<unsigned(Index)>& in_x) {
  LocalCheck c;
  for (auto [h, r] : req) {
    unsigned got = in_x(h);
    if (got == 0) c.missing.push_back(h);
    else if (std::popcount(got) > 1) c.repeated.push_back(h);
    else if (got != r) c.wrong_way.push_back(h);
  }
  return c;
}

std::string describe(const LocalCheck& w, const std::string& x, const std::string& what,
                     const std::string& way) {
  std::string s;
  auto add = [&](const std::string& part) { s += (s.empty() ? "" : "; ") + part; };
  if (!w.missing.empty())
    add("hexes of " + what + " not in " + x + ": " + id_list(w.missing) +
        " (first condition: " + what + " is not included in " + x + ")");
  if (!w.repeated.empty())
    add("hexes in " + x + " more than once: " + id_list(w.repeated) +
        " (second condition: " + x + " is not simply connected locally)");
  if (!w.wrong_way.empty())
    add("hexes in " + x + " once but not " + way + ": " + id_list(w.wrong_way) +
        " (second condition)");
  return s;
}

}  // namespace

MeshOnModel::MeshOnModel(const HexMesh& m, const Topology& t, const Sheets& s, const Chords& c,
                         const Association& a)
    : mesh(m), topo(t), sheets(s), chords(c), assoc(a) {
  if (a.face_surface.size() != static_cast<size_t>(t.num_faces()) ||
      a.edge_curve.size() != static_cast<size_t>(t.num_edges()))
    throw Error("association was built on another topology (face/edge counts differ)");
  surface_hexfaces.resize(a.num_surfaces);
  curve_side_hexfaces.resize(a.num_curves());
  for (Index f : t.boundary_faces) {
    int s = a.face_surface[f];
    if (s < 0) continue;
    const HexFace hf = t.face_hexes[f][0];
    surface_hexfaces[s].push_back(hf);
    std::vector<int> curves;
    for (int le : ref::face_edges(hf.local)) {
      int c = a.edge_curve[t.hex_edges[hf.hex][le]];
      if (c >= 0) curves.push_back(c);
    }
    std::sort(curves.begin(), curves.end());
    curves.erase(std::unique(curves.begin(), curves.end()), curves.end());
    for (int c : curves)
      for (int i = 0; i < 2; ++i)
        if (a.curve_surfaces[c][i] == s) curve_side_hexfaces[c][i].push_back(hf);
  }
}

// ---- Def. 9 ----

std::string Capture::reason() const {
  if (captures) return "";
  if (hexes == 0) return "surface " + std::to_string(surface) + " has no mesh face (Def. 8)";
  return "sheet " + std::to_string(sheet) + " does not capture surface " +
         std::to_string(surface) + ": " +
         describe(why, "sheet " + std::to_string(sheet), "H_s",
                  "through the edge group transversal to its face on the surface");
}

Capture captures(const MeshOnModel& g, Index P, int s) {
  Capture c;
  c.sheet = P;
  c.surface = s;
  // Required: the edge groups transversal to the hex's faces on s (group a for a face of
  // axis a: its edges cross the face).
  auto req = required_masks(g.surface_hexfaces.at(s),
                            [](Index, int local) { return 1u << ref::face_axis(local); });
  c.hexes = static_cast<Index>(req.size());
  c.why = check_once_the_right_way(req, [&](Index h) {
    unsigned m = 0;
    for (int k = 0; k < 3; ++k)
      if (g.sheets.hex_sheet[h][k] == P) m |= 1u << k;
    return m;
  });
  c.captures = c.hexes > 0 && c.why.ok();
  return c;
}

Capture capturing_sheet(const MeshOnModel& g, int s) {
  const auto& hf = g.surface_hexfaces.at(s);
  if (hf.empty()) {
    Capture c;
    c.surface = s;
    return c;
  }
  return captures(g, g.sheets.hex_sheet[hf[0].hex][ref::face_axis(hf[0].local)], s);
}

std::vector<Index> transversal_sheets(const MeshOnModel& g, int s) {
  std::vector<Index> out;
  for (const HexFace& x : g.surface_hexfaces.at(s))
    out.push_back(g.sheets.hex_sheet[x.hex][ref::face_axis(x.local)]);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// ---- Def. 10 ----

std::string ChordCapture::reason() const {
  if (fundamental) return "";
  std::string head = "curve " + std::to_string(curve) + " on surface " + std::to_string(surface);
  if (hexes == 0) return head + ": no face of the surface has an edge on the curve (Def. 8)";
  return head + ": chord " + std::to_string(chord) + " is not fundamental: " +
         describe(why, "chord " + std::to_string(chord), "H_c", "along the curve");
}

namespace {
/// Directions (edge groups = chord axes) of the hex's edges on c within its face on s.
unsigned curve_directions(const MeshOnModel& g, int c, Index h, int local) {
  unsigned m = 0;
  for (int le : ref::face_edges(local))
    if (g.assoc.edge_curve[g.topo.hex_edges[h][le]] == c) m |= 1u << ref::edge_group(le);
  return m;
}
}  // namespace

ChordCapture is_fundamental_chord(const MeshOnModel& g, Index k, int c, int side) {
  ChordCapture r;
  r.curve = c;
  r.side = side;
  r.surface = g.assoc.curve_surfaces.at(c)[side];
  r.chord = k;
  auto req = required_masks(g.curve_side_hexfaces.at(c)[side], [&](Index h, int local) {
    return curve_directions(g, c, h, local);
  });
  r.hexes = static_cast<Index>(req.size());
  r.why = check_once_the_right_way(req, [&](Index h) {
    unsigned m = 0;
    for (int a = 0; a < 3; ++a)
      if (g.chords.hex_chord[h][a] == k) m |= 1u << a;
    return m;
  });
  r.fundamental = r.hexes > 0 && r.why.ok();
  return r;
}

std::array<ChordCapture, 2> fundamental_chords(const MeshOnModel& g, int c) {
  std::array<ChordCapture, 2> out;
  for (int i = 0; i < 2; ++i) {
    const auto& hf = g.curve_side_hexfaces.at(c)[i];
    Index k = kNone;
    if (!hf.empty()) {
      unsigned dirs = curve_directions(g, c, hf[0].hex, hf[0].local);
      k = g.chords.hex_chord[hf[0].hex][std::countr_zero(dirs)];
    }
    out[i] = is_fundamental_chord(g, k, c, i);
  }
  return out;
}

ChordCapture fundamental_chords(const MeshOnModel& g, int c, int s) {
  const auto& cs = g.assoc.curve_surfaces.at(c);
  if (cs[0] != s && cs[1] != s)
    throw Error("surface " + std::to_string(s) + " is not adjacent to curve " + std::to_string(c));
  return fundamental_chords(g, c)[cs[0] == s ? 0 : 1];
}

// ---- Defs. 11-13 ----

std::vector<int> SheetLevels::levels() const {
  std::vector<int> l;
  if (!level1.empty()) l.push_back(1);
  if (!level2.empty()) l.push_back(2);
  if (!level3.empty()) l.push_back(3);
  return l;
}

FunSheetLevels fun_sheet_levels(const MeshOnModel& g) {
  FunSheetLevels L;
  const int ns = g.assoc.num_surfaces, nc = g.assoc.num_curves();
  const Index np = g.sheets.count();
  L.sheets.resize(np);
  std::vector<std::vector<int>> captured(np);
  for (int s = 0; s < ns; ++s) {
    L.surfaces.push_back(capturing_sheet(g, s));
    if (L.surfaces.back().captures) captured[L.surfaces.back().sheet].push_back(s);
  }
  // Level 1 vs 2 (Defs. 11-12): is P covered by the H_s of the surfaces it captures?
  std::vector<char> covered(g.mesh.num_hexes(), 0);
  std::vector<char> level12(np, 0);
  for (Index P = 0; P < np; ++P) {
    if (captured[P].empty()) continue;
    for (int s : captured[P])
      for (const HexFace& x : g.surface_hexfaces[s]) covered[x.hex] = 1;
    bool all = true;
    for (Index h : g.sheets.sheet_hexes[P]) all = all && covered[h];
    for (int s : captured[P])
      for (const HexFace& x : g.surface_hexfaces[s]) covered[x.hex] = 0;
    (all ? L.sheets[P].level1 : L.sheets[P].level2) = captured[P];
    level12[P] = 1;
  }
  // Level 3 (Def. 13): the other sheet of a fundamental chord whose one sheet is level 1/2.
  L.curve_level3.resize(nc);
  for (int c = 0; c < nc; ++c) {
    L.curves.push_back(fundamental_chords(g, c));
    auto& l3 = L.curve_level3[c];
    for (const ChordCapture& k : L.curves.back()) {
      if (!k.fundamental) continue;
      auto [A, B] = g.chords.chord_sheets[k.chord];
      if (level12[B]) l3.push_back(A);
      if (level12[A]) l3.push_back(B);
    }
    std::sort(l3.begin(), l3.end());
    l3.erase(std::unique(l3.begin(), l3.end()), l3.end());
    for (Index P : l3) L.sheets[P].level3.push_back(c);
  }
  return L;
}

SheetLevels fun_sheet_level(const MeshOnModel& g, Index sheet) {
  return fun_sheet_levels(g).sheets.at(sheet);
}

// ---- Def. 14 ----

FundamentalReport is_fundamental(const MeshOnModel& g) {
  FundamentalReport r;
  r.levels = fun_sheet_levels(g);
  const auto& L = r.levels;
  if (g.assoc.num_surfaces == 0)
    r.violations.push_back({"Def. 7", "model", "the geometric model has no surface"});
  for (Index f : g.assoc.unassociated_faces)
    if (r.violations.size() < 1000)
      r.violations.push_back({"Def. 8", "face " + std::to_string(f),
                              "boundary face on no geometric surface"});
  for (int s = 0; s < g.assoc.num_surfaces; ++s) {
    const Capture& c = L.surfaces[s];
    if (c.hexes == 0)
      r.violations.push_back({"Def. 8", "surface " + std::to_string(s),
                              "no mesh face is associated with the surface"});
    else if (!c.captures)
      r.violations.push_back({"Def. 14 (1)", "surface " + std::to_string(s),
                              "no level 1 or 2 fun sheet captures it: " + c.reason()});
  }
  auto sheet_is_12 = [&](Index P) {
    return !L.sheets[P].level1.empty() || !L.sheets[P].level2.empty();
  };
  for (int c = 0; c < g.assoc.num_curves(); ++c) {
    const auto& cs = g.assoc.curve_surfaces[c];
    std::string entity = "curve " + std::to_string(c) + " (surfaces " + std::to_string(cs[0]) +
                         ", " + std::to_string(cs[1]) + ")";
    for (const ChordCapture& k : L.curves[c]) {
      if (!k.fundamental) {
        r.violations.push_back({"Def. 14 (2)", entity,
                                "no fundamental chord on surface " + std::to_string(k.surface) +
                                    ": " + k.reason()});
        continue;
      }
      auto [A, B] = g.chords.chord_sheets[k.chord];
      if (!sheet_is_12(A) && !sheet_is_12(B))
        r.violations.push_back(
            {"Def. 14 (2)", entity,
             "fundamental chord " + std::to_string(k.chord) + " on surface " +
                 std::to_string(k.surface) + " lies in sheets " + std::to_string(A) + " and " +
                 std::to_string(B) + ", neither of which is a level 1 or 2 fun sheet"});
    }
  }
  r.fundamental = r.violations.empty();
  return r;
}

}  // namespace funsheet
