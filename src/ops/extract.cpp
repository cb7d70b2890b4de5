#include "ops/extract.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>

#include "dual/sheets.hpp"
#include "mesh/reference_hex.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"
#include "ops/entity.hpp"
#include <unordered_map>

namespace funsheet {

const char* to_string(ExtractRefusal r) {
  switch (r) {
    case ExtractRefusal::None: return "none";
    case ExtractRefusal::NoSuchSheet: return "no_such_sheet";
    case ExtractRefusal::Protected: return "protected";
    case ExtractRefusal::SelfIntersecting: return "self_intersecting";
    case ExtractRefusal::SelfTouching: return "self_touching";
    case ExtractRefusal::IncompatibleEntities: return "incompatible_entities";
    case ExtractRefusal::DegenerateHex: return "degenerate_hex";
    case ExtractRefusal::DuplicateHex: return "duplicate_hex";
    case ExtractRefusal::InvalidResult: return "invalid_result";
    case ExtractRefusal::LowValenceEdge: return "low_valence_edge";
    case ExtractRefusal::SurfaceLost: return "surface_lost";
    case ExtractRefusal::MergesSheets: return "merges_sheets";
    case ExtractRefusal::RemovesOtherSheet: return "removes_other_sheet";
    case ExtractRefusal::CollapsesThinPart: return "collapses_thin_part";
    case ExtractRefusal::GluesBoundary: return "glues_boundary";
    case ExtractRefusal::EmptyResult: return "empty_result";
  }
  return "?";
}

namespace {

std::string set_text(const std::vector<int>& s) {
  if (s.empty()) return "the volume";
  std::string out = s.size() == 1 ? "surface " : (s.size() == 2 ? "curve of surfaces " : "vertex of surfaces ");
  for (size_t i = 0; i < s.size(); ++i) out += (i ? "," : "") + std::to_string(s[i]);
  return out;
}

ExtractResult refuse(ExtractRefusal r, std::string msg) {
  ExtractResult x;
  x.refusal = r;
  x.message = "extraction refused (" + std::string(to_string(r)) + "): " + std::move(msg);
  return x;
}

}  // namespace

bool input_had_low_valence_edge(const Topology& t, const Topology& t2, const std::vector<Index>& input_hex, Index e2) {
  const size_t v = t2.edge_hexes[e2].size();
  for (Index h2 : t2.edge_hexes[e2]) {
    const Index h = input_hex[h2];
    if (h == kNone) continue;
    const Index e = t.hex_edges[h][t2.local_edge(h2, e2)];
    if (!t.is_boundary_edge[e] && t.edge_hexes[e].size() <= v) return true;
  }
  return false;
}

namespace {

/// The reference validation: the whole result rebuilt and checked (O(mesh)), with the
/// verdicts in the priority the incremental path uses (degenerate, duplicate, invalid, low
/// valence, sheets merging or vanishing, surfaces lost), so both give the same reason.
ExtractResult global_checks(const FaceLabels& labels, const Topology& t, const Sheets& S, Index s,
                            const HexMesh& out, const FaceLabels& out_labels,
                            const std::vector<Index>& hex_map, const std::string& name) {
  const Topology t2 = build_topology(out);
  {
    auto rank = [](Problem p) {
      return p == Problem::RepeatedNode ? 0 : (p == Problem::DuplicateHex ? 1 : 2);
    };
    const Diagnostic* worst = nullptr;
    std::vector<Diagnostic> diags = validate(out, t2, 1);
    for (const Diagnostic& d : diags)
      if (is_combinatorial(d.problem) && (!worst || rank(d.problem) < rank(worst->problem))) worst = &d;
    if (worst) {
      ExtractRefusal why = worst->problem == Problem::RepeatedNode   ? ExtractRefusal::DegenerateHex
                           : worst->problem == Problem::DuplicateHex ? ExtractRefusal::DuplicateHex
                                                                     : ExtractRefusal::InvalidResult;
      return refuse(why, "collapsing " + name + " would leave an invalid mesh: " + worst->message);
    }
  }
  std::vector<Index> input_hex(out.hexes.size(), kNone);
  for (Index h = 0; h < static_cast<Index>(hex_map.size()); ++h)
    if (hex_map[h] != kNone) input_hex[hex_map[h]] = h;
  for (Index e = 0; e < t2.num_edges(); ++e)
    if (!t2.is_boundary_edge[e] && t2.edge_hexes[e].size() < 3 &&
        !input_had_low_valence_edge(t, t2, input_hex, e))
      return refuse(ExtractRefusal::LowValenceEdge,
                    "collapsing " + name + " would leave interior edge (nodes " +
                        std::to_string(t2.edges[e][0]) + ", " + std::to_string(t2.edges[e][1]) +
                        ") in " + std::to_string(t2.edge_hexes[e].size()) + " hexes");
  {
    // Each new sheet must come from one old sheet (through the surviving hexes, whose local
    // edge groups are unchanged), and every old sheet but s must survive.
    Sheets S2 = primal_sheets(out, t2);
    std::vector<Index> from(S2.count(), kNone);
    std::vector<char> survives(S.count(), 0);
    for (Index h = 0; h < static_cast<Index>(hex_map.size()); ++h) {
      if (hex_map[h] == kNone) continue;
      for (int g = 0; g < 3; ++g) {
        Index o = S.hex_sheet[h][g], n = S2.hex_sheet[hex_map[h]][g];
        survives[o] = 1;
        if (from[n] == kNone) from[n] = o;
        if (from[n] != o)
          return refuse(ExtractRefusal::MergesSheets, "collapsing " + name + " would merge sheets " +
                                                          std::to_string(from[n]) + " and " +
                                                          std::to_string(o));
      }
    }
    for (Index o = 0; o < S.count(); ++o)
      if (o != s && !survives[o])
        return refuse(ExtractRefusal::RemovesOtherSheet,
                      "collapsing " + name + " would remove sheet " + std::to_string(o) +
                          " too (all its hexes lie in " + name + ")");
    if (S2.count() != S.count() - 1)
      return refuse(ExtractRefusal::MergesSheets,
                    "collapsing " + name + " would leave " + std::to_string(S2.count()) +
                        " sheets instead of " + std::to_string(S.count() - 1) +
                        " (another sheet would split)");
  }
  {
    std::set<int> before, after;
    for (Index f : t.boundary_faces) {
      HexFace q = t.face_hexes[f][0];
      if (is_surface_label(labels[q.hex][q.local])) before.insert(labels[q.hex][q.local]);
    }
    for (Index f : t2.boundary_faces) {
      HexFace q = t2.face_hexes[f][0];
      if (is_surface_label(out_labels[q.hex][q.local])) after.insert(out_labels[q.hex][q.local]);
    }
    for (int l : before)
      if (!after.count(l))
        return refuse(ExtractRefusal::SurfaceLost,
                      "collapsing " + name + " would remove every face of surface " +
                          std::to_string(l));
  }
  return {};
}

// ---- The incremental path: everything below touches the sheet's hexes and the hexes at
// its nodes (their faces and edges) only. ----

/// Sorted surface labels of the boundary faces at node n (ops/entity.hpp's node_entity on
/// the dynamic mesh).
template <class IsBoundary>
std::vector<int> dynamic_node_entity(const DynamicHexMesh& d, Index n, IsBoundary&& boundary_face) {
  return boundary_labels_at(d.hexes, d.node_hexes[n], d.labels, n, boundary_face);
}

int group_in(const DynamicHexMesh& d, Index h, Index s) {
  return d.hex_sheet[h][0] == s ? 0 : (d.hex_sheet[h][1] == s ? 1 : 2);
}

std::array<Index, 2> edge_key(Index u, Index v) { return {std::min(u, v), std::max(u, v)}; }

/// Removes h from the hex list of every sheet through it (O(1) each: swap with the last).
void unlink_from_sheets(DynamicHexMesh& d, Index h) {
  for (int g = 0; g < 3; ++g) {
    Index s = d.hex_sheet[h][g];
    if (s == kNone || d.sheet_pos[h][g] == kNone) continue;
    auto& list = d.sheet_hexes[s];
    Index i = d.sheet_pos[h][g], last = list.back();
    list[i] = last;
    list.pop_back();
    for (int k = 0; k < 3; ++k)
      if (d.hex_sheet[last][k] == s && d.sheet_pos[last][k] != kNone) d.sheet_pos[last][k] = i;
    d.sheet_pos[h][g] = kNone;
    if (list.empty()) --d.live_sheets;
  }
}

void erase_value(std::vector<Index>& v, Index x) {
  auto it = std::find(v.begin(), v.end(), x);
  if (it != v.end()) {
    *it = v.back();
    v.pop_back();
  }
}

}  // namespace

ExtractResult extract_sheet(DynamicHexMesh& d, Index s, const ExtractOptions& opt) {
  const std::string name = "sheet " + std::to_string(s);
  if (!d.sheet_alive(s))
    return refuse(ExtractRefusal::NoSuchSheet,
                  name + " does not exist (the mesh has " + std::to_string(d.live_sheets) +
                      " sheets, ids below " + std::to_string(d.num_sheet_ids()) + ")");
  if (std::find(opt.protected_sheets.begin(), opt.protected_sheets.end(), s) !=
          opt.protected_sheets.end() ||
      (opt.is_protected && opt.is_protected(s)))
    return refuse(ExtractRefusal::Protected, name + " is protected");
  // The sheet's hexes, ascending (the order the global path visits them in).
  std::vector<Index> sh = d.sheet_hexes[s];
  std::sort(sh.begin(), sh.end());
  for (Index h : sh)
    if ((d.hex_sheet[h][0] == s) + (d.hex_sheet[h][1] == s) + (d.hex_sheet[h][2] == s) > 1)
      return refuse(ExtractRefusal::SelfIntersecting, name + " self-intersects");
  auto in_sheet = [&](Index h) { return d.hex_sheet[h][0] == s || d.hex_sheet[h][1] == s || d.hex_sheet[h][2] == s; };
  // The sheet's edges (E_e of Def. 3): the group-g edges of its hexes, as node pairs.
  std::vector<std::array<Index, 2>> edges;
  for (Index h : sh) {
    int g = group_in(d, h, s);
    for (int k = 0; k < 4; ++k) {
      const auto& e = ref::kEdges[4 * g + k];
      edges.push_back(edge_key(d.hexes[h][e[0]], d.hexes[h][e[1]]));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<Index> snodes;
  for (const auto& e : edges) snodes.insert(snodes.end(), e.begin(), e.end());
  std::sort(snodes.begin(), snodes.end());
  if (std::adjacent_find(snodes.begin(), snodes.end()) != snodes.end())
    return refuse(ExtractRefusal::SelfTouching,
                  name + " self-touches (a node is an end of two of its edges)");
  auto is_snode = [&](Index n) { return std::binary_search(snodes.begin(), snodes.end(), n); };
  // Whether a face is on the boundary, asked many times per face below: memoized.
  std::unordered_map<long long, bool> boundary_memo;
  auto boundary_face = [&](Index h, int f) {
    auto [it, fresh] = boundary_memo.try_emplace(h * 6LL + f, false);
    if (fresh) it->second = d.boundary_face(h, f);
    return it->second;
  };

  // Merge map (as on a HexMesh): the kept end is on the lower-dimensional entity, the lower
  // id when equal, at its position or the midpoint.
  std::unordered_map<Index, Index> rep;  // gone -> kept
  std::vector<std::pair<Index, Vec3>> moved;
  for (const auto& [a, b] : edges) {
    std::vector<int> A = dynamic_node_entity(d, a, boundary_face),
                     B = dynamic_node_entity(d, b, boundary_face);
    bool a_in_b = std::includes(B.begin(), B.end(), A.begin(), A.end());
    bool b_in_a = std::includes(A.begin(), A.end(), B.begin(), B.end());
    if ((!a_in_b && !b_in_a) || (A.size() >= 3 && B.size() >= 3))
      return refuse(ExtractRefusal::IncompatibleEntities,
                    "an edge would merge node " + std::to_string(a) + " (on " + set_text(A) +
                        ") with node " + std::to_string(b) + " (on " + set_text(B) + ")");
    Index keep = A.size() == B.size() ? a : (A.size() > B.size() ? a : b);
    Index gone = keep == a ? b : a;
    rep[gone] = keep;
    moved.emplace_back(keep, A.size() == B.size() ? (d.nodes[a] + d.nodes[b]) * 0.5 : d.nodes[keep]);
  }
  auto map_node = [&](Index n) {
    auto it = rep.find(n);
    return it == rep.end() ? n : it->second;
  };

  // Labels of the glued faces, carried to the faces across them (pending until applied).
  std::unordered_map<long long, int> new_label;  // hex * 6 + local face -> label
  for (Index h : sh) {
    int g = group_in(d, h, s);
    HexFace side[2];
    bool on_boundary[2];
    for (int k = 0; k < 2; ++k) {
      side[k] = d.across(h, 2 * g + k);
      on_boundary[k] = side[k].hex == kNone;
    }
    if (on_boundary[0] && on_boundary[1])
      return refuse(ExtractRefusal::CollapsesThinPart,
                    "hex " + std::to_string(h) + " of " + name +
                        " has both faces across the sheet on the boundary: the collapse would "
                        "flatten a one-hex-thick part of the mesh");
    int la = d.labels[h][2 * g], lb = d.labels[h][2 * g + 1];
    int merged = on_boundary[0] != on_boundary[1] ? (on_boundary[0] ? la : lb)
                                                   : (la != kNoLabel ? la : lb);
    for (const HexFace& q : side)
      if (q.hex != kNone) new_label[q.hex * 6LL + q.local] = merged;
  }
  auto label_after = [&](Index h, int f) {
    auto it = new_label.find(h * 6LL + f);
    return it == new_label.end() ? d.labels[h][f] : it->second;
  };
  if (d.live_hexes == static_cast<Index>(sh.size()))
    return refuse(ExtractRefusal::EmptyResult, name + " holds every hex");

  // A: the surviving hexes at the sheet's nodes: the only hexes whose nodes change.
  std::vector<Index> A;
  for (Index n : snodes)
    for (Index h : d.node_hexes[n])
      if (!in_sheet(h)) A.push_back(h);
  std::sort(A.begin(), A.end());
  A.erase(std::unique(A.begin(), A.end()), A.end());
  const Index neighbourhood = static_cast<Index>(A.size() + sh.size());
  auto refuse = [&](ExtractRefusal why, std::string msg) {
    ExtractResult x = funsheet::refuse(why, std::move(msg));
    x.neighbourhood_hexes = neighbourhood;
    return x;
  };
  auto mapped = [&](Index h) {
    Hex x = d.hexes[h];
    for (Index& n : x) n = map_node(n);
    return x;
  };
  // Old boundary faces of A (whether each of its faces is on the boundary now).
  std::vector<std::array<char, 6>> was_boundary(A.size());
  for (size_t i = 0; i < A.size(); ++i)
    for (int f = 0; f < 6; ++f) was_boundary[i][f] = boundary_face(A[i], f);

  // Two boundary faces glued into one interior face.
  {
    std::vector<std::pair<std::array<Index, 4>, Index>> faces;
    for (size_t i = 0; i < A.size(); ++i)
      for (int f = 0; f < 6; ++f) {
        if (!was_boundary[i][f]) continue;
        std::array<Index, 4> k;
        for (int j = 0; j < 4; ++j) k[j] = map_node(d.hexes[A[i]][ref::kFaces[f][j]]);
        std::sort(k.begin(), k.end());
        faces.push_back({k, A[i]});
      }
    std::sort(faces.begin(), faces.end());
    for (size_t i = 1; i < faces.size(); ++i)
      if (faces[i].first == faces[i - 1].first)
        return refuse(ExtractRefusal::GluesBoundary,
                      "collapsing " + name + " would glue boundary faces of hexes " +
                          std::to_string(faces[i - 1].second) + " and " +
                          std::to_string(faces[i].second) + " together");
  }

  // Validity of the result around the sheet, by the priority global_checks uses: degenerate,
  // duplicate, invalid (faces, boundary edges, pinches), low valence, sheets, surfaces.
  auto fail = [&](ExtractRefusal r, const std::string& what) {
    return refuse(r, "collapsing " + name + " would leave an invalid mesh: " + what);
  };
  {
    std::vector<std::pair<Hex, Index>> keys;
    for (Index h : A) {
      Hex k = mapped(h);
      std::sort(k.begin(), k.end());
      if (std::adjacent_find(k.begin(), k.end()) != k.end())
        return fail(ExtractRefusal::DegenerateHex,
                    "hex " + std::to_string(h) + " would list node " +
                        std::to_string(*std::adjacent_find(k.begin(), k.end())) + " twice");
      keys.emplace_back(k, h);
    }
    std::sort(keys.begin(), keys.end());
    for (size_t i = 1; i < keys.size(); ++i)
      if (keys[i].first == keys[i - 1].first)
        return fail(ExtractRefusal::DuplicateHex, "hexes " + std::to_string(keys[i - 1].second) +
                                                      " and " + std::to_string(keys[i].second) +
                                                      " would have the same nodes");
  }
  // Faces of A with a sheet node: valence, orientation, and the new boundary faces.
  struct LocalFace {
    std::array<Index, 4> key, cyc;
    Index hex;
    int local;
  };
  std::vector<LocalFace> lf;
  for (Index h : A) {
    Hex x = mapped(h);
    for (int f = 0; f < 6; ++f) {
      bool touched = false;
      std::array<Index, 4> q;
      for (int k = 0; k < 4; ++k) {
        touched = touched || is_snode(d.hexes[h][ref::kFaces[f][k]]);
        q[k] = x[ref::kFaces[f][k]];
      }
      if (!touched) continue;
      std::array<Index, 4> key = q;
      std::sort(key.begin(), key.end());
      lf.push_back({key, canonical_face(q), h, f});
    }
  }
  std::sort(lf.begin(), lf.end(), [](const LocalFace& a, const LocalFace& b) { return a.key < b.key; });
  std::vector<const LocalFace*> new_boundary;
  for (size_t i = 0; i < lf.size();) {
    size_t j = i;
    while (j < lf.size() && lf[j].key == lf[i].key) ++j;
    if (j - i > 2) return fail(ExtractRefusal::InvalidResult, "a face would be shared by " + std::to_string(j - i) + " hexes");
    if (j - i == 2) {
      const auto& a = lf[i].cyc;
      const auto& b = lf[i + 1].cyc;
      if (!(a[0] == b[0] && a[1] == b[3] && a[2] == b[2] && a[3] == b[1]))
        return fail(ExtractRefusal::InvalidResult, "hexes " + std::to_string(lf[i].hex) + " and " +
                                                       std::to_string(lf[i + 1].hex) +
                                                       " would traverse their shared face in the same direction");
    } else {
      new_boundary.push_back(&lf[i]);
    }
    i = j;
  }
  // A boundary face without a sheet node is unchanged by the collapse (its hex is not in A
  // or is, but keeps that face as it is).
  auto unchanged_boundary_face = [&](Index h, int f) {
    for (int k = 0; k < 4; ++k)
      if (is_snode(d.hexes[h][ref::kFaces[f][k]])) return false;
    return boundary_face(h, f);
  };
  std::map<std::array<Index, 2>, int> bcount;  // new boundary quads at each edge
  for (const LocalFace* f : new_boundary)
    for (int k = 0; k < 4; ++k) ++bcount[edge_key(f->cyc[k], f->cyc[(k + 1) % 4])];
  std::set<std::array<Index, 2>> region_edges;
  for (const LocalFace& f : lf)
    for (int k = 0; k < 4; ++k) region_edges.insert(edge_key(f.cyc[k], f.cyc[(k + 1) % 4]));
  std::map<std::array<Index, 2>, int> hex_count;  // hexes of A at each (mapped) edge
  for (Index h : A) {
    Hex x = mapped(h);
    for (int e = 0; e < 12; ++e) ++hex_count[edge_key(x[ref::kEdges[e][0]], x[ref::kEdges[e][1]])];
  }
  // Per region edge: its boundary quads after the collapse (each boundary edge in exactly 2)
  // and its hexes (an interior edge in at least 3; checked after every invalidity).
  std::vector<std::pair<std::array<Index, 2>, Index>> interior_valence;
  for (const auto& e : region_edges) {
    auto bc = bcount.find(e);
    int boundary = bc == bcount.end() ? 0 : bc->second;
    Index hexes = 0;
    if (is_snode(e[0]) || is_snode(e[1])) {
      hexes = hex_count[e];
    } else {
      // An edge off the sheet: its hexes are unchanged; add its unchanged boundary quads.
      for (Index h : d.node_hexes[e[0]]) {
        int le = -1;
        for (int k = 0; k < 12 && le < 0; ++k) {
          Index u = d.hexes[h][ref::kEdges[k][0]], v = d.hexes[h][ref::kEdges[k][1]];
          if (edge_key(u, v) == e) le = k;
        }
        if (le < 0) continue;
        ++hexes;
        for (int f : ref::edge_faces(le)) boundary += unchanged_boundary_face(h, f);
      }
    }
    if (boundary != 0 && boundary != 2)
      return fail(ExtractRefusal::InvalidResult, "boundary edge (nodes " + std::to_string(e[0]) + ", " +
                                                     std::to_string(e[1]) + ") would lie in " +
                                                     std::to_string(boundary) + " boundary quads");
    if (boundary == 0) interior_valence.emplace_back(e, hexes);
  }
  // Pinched boundary nodes: the boundary quads at every node of the region's faces.
  std::set<Index> region_nodes;
  for (const LocalFace& f : lf) region_nodes.insert(f.cyc.begin(), f.cyc.end());
  for (Index n : region_nodes) {
    std::vector<std::array<Index, 2>> links;  // the two neighbours of n in each quad
    auto add = [&](const std::array<Index, 4>& q) {
      for (int k = 0; k < 4; ++k)
        if (q[k] == n) links.push_back({q[(k + 3) % 4], q[(k + 1) % 4]});
    };
    for (const LocalFace* f : new_boundary)
      if (std::find(f->cyc.begin(), f->cyc.end(), n) != f->cyc.end()) add(f->cyc);
    if (!is_snode(n))
      for (Index h : d.node_hexes[n])
        for (int f = 0; f < 6; ++f) {
          std::array<Index, 4> q;
          for (int k = 0; k < 4; ++k) q[k] = d.hexes[h][ref::kFaces[f][k]];
          if (std::find(q.begin(), q.end(), n) != q.end() && unchanged_boundary_face(h, f)) add(q);
        }
    if (links.size() < 2) continue;
    std::vector<size_t> parent(links.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](size_t i) {
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    for (size_t i = 0; i < links.size(); ++i)
      for (size_t j = i + 1; j < links.size(); ++j)
        if (links[i][0] == links[j][0] || links[i][0] == links[j][1] || links[i][1] == links[j][0] ||
            links[i][1] == links[j][1])
          parent[find(i)] = find(j);
    size_t comps = 0;
    for (size_t i = 0; i < links.size(); ++i) comps += find(i) == i;
    if (comps > 1)
      return fail(ExtractRefusal::InvalidResult, "boundary node " + std::to_string(n) +
                                                     " would be pinched (" + std::to_string(comps) + " fans)");
  }
  // An interior edge of the input already in fewer than 3 hexes (a doublet of the input)
  // that stays so is not the collapse's doing: input_interior_valence(u, v) is edge (u, v)'s
  // hex count before the collapse, 0 when it is a boundary edge.
  auto input_interior_valence = [&](Index u, Index v) -> Index {
    Index hexes = 0;
    for (Index h : d.node_hexes[u]) {
      int le = -1;
      for (int k = 0; k < 12 && le < 0; ++k)
        if (edge_key(d.hexes[h][ref::kEdges[k][0]], d.hexes[h][ref::kEdges[k][1]]) == edge_key(u, v)) le = k;
      if (le < 0) continue;
      ++hexes;
      for (int f : ref::edge_faces(le))
        if (boundary_face(h, f)) return 0;
    }
    return hexes;
  };
  auto input_had = [&](const std::array<Index, 2>& e, Index hexes) {
    if (!is_snode(e[0]) && !is_snode(e[1])) return true;  // off the sheet: unchanged
    for (Index h : A)
      for (int k = 0; k < 12; ++k) {
        const Index u = d.hexes[h][ref::kEdges[k][0]], v = d.hexes[h][ref::kEdges[k][1]];
        if (edge_key(map_node(u), map_node(v)) != e) continue;
        const Index before = input_interior_valence(u, v);
        if (before > 0 && before <= hexes) return true;
      }
    return false;
  };
  for (const auto& [e, hexes] : interior_valence)
    if (hexes < 3 && !input_had(e, hexes))
      return refuse(ExtractRefusal::LowValenceEdge,
                    "collapsing " + name + " would leave interior edge (nodes " + std::to_string(e[0]) +
                        ", " + std::to_string(e[1]) + ") in " + std::to_string(hexes) + " hexes");
  // Other sheets merging: two edges of different sheets becoming one edge.
  {
    std::map<std::array<Index, 2>, Index> edge_sheet;
    for (Index h : A) {
      Hex x = mapped(h);
      for (int e = 0; e < 12; ++e) {
        Index sheet_of_edge = d.hex_sheet[h][ref::edge_group(e)];
        auto [it, fresh] = edge_sheet.try_emplace(edge_key(x[ref::kEdges[e][0]], x[ref::kEdges[e][1]]), sheet_of_edge);
        if (!fresh && it->second != sheet_of_edge)
          return refuse(ExtractRefusal::MergesSheets,
                        "collapsing " + name + " would merge sheets " + std::to_string(it->second) +
                            " and " + std::to_string(sheet_of_edge));
      }
    }
    // A sheet crossing s survives iff one of its edges does; its surviving hexes next to s
    // are in A (all nodes of s's hexes are sheet nodes), so A's edges tell.
    std::set<Index> alive;
    for (auto& [key, other] : edge_sheet) alive.insert(other);
    for (Index h : sh)
      for (int g = 0; g < 3; ++g) {
        Index o = d.hex_sheet[h][g];
        if (o != s && !alive.count(o))
          return refuse(ExtractRefusal::RemovesOtherSheet,
                        "collapsing " + name + " would remove sheet " + std::to_string(o) +
                            " too (all its hexes lie in " + name + ")");
      }
  }
  // Surfaces: the boundary faces with a sheet node are replaced by the new boundary faces;
  // a surface label must keep at least one face.
  std::map<int, Index> delta;
  {
    std::vector<Index> at;  // every hex at a sheet node (A and the sheet's hexes)
    for (Index n : snodes) at.insert(at.end(), d.node_hexes[n].begin(), d.node_hexes[n].end());
    std::sort(at.begin(), at.end());
    at.erase(std::unique(at.begin(), at.end()), at.end());
    for (Index h : at)
      for (int f = 0; f < 6; ++f) {
        if (!is_surface_label(d.labels[h][f])) continue;
        bool touched = false;
        for (int k = 0; k < 4; ++k) touched = touched || is_snode(d.hexes[h][ref::kFaces[f][k]]);
        if (touched && boundary_face(h, f)) --delta[d.labels[h][f]];
      }
    for (const LocalFace* f : new_boundary) {
      int l = label_after(f->hex, f->local);
      if (is_surface_label(l)) ++delta[l];
    }
    for (auto [l, dl] : delta) {
      auto it = d.surface_faces.find(l);
      Index before = it == d.surface_faces.end() ? 0 : it->second;
      if (before > 0 && before + dl <= 0)
        return refuse(ExtractRefusal::SurfaceLost, "collapsing " + name +
                                                       " would remove every face of surface " +
                                                       std::to_string(l));
    }
  }

  // Apply: remove the sheet's hexes, merge the ends, carry the labels.
  ExtractResult r;
  r.neighbourhood_hexes = neighbourhood;
  for (Index h : sh) {
    d.hex_alive[h] = 0;
    --d.live_hexes;
    for (Index n : d.hexes[h]) erase_value(d.node_hexes[n], h);
    unlink_from_sheets(d, h);
  }
  r.removed_hexes = static_cast<Index>(sh.size());
  r.removed = sh;
  for (auto& [key, l] : new_label) d.labels[key / 6][key % 6] = l;
  for (auto& [gone, keep] : rep) {
    for (Index h : d.node_hexes[gone]) {
      std::replace(d.hexes[h].begin(), d.hexes[h].end(), gone, keep);
      d.node_hexes[keep].push_back(h);
    }
    d.node_hexes[gone].clear();
    d.node_rep[gone] = keep;
    r.merged.emplace_back(gone, keep);
  }
  for (auto& [keep, p] : moved) d.nodes[keep] = p;
  for (auto [l, dl] : delta) d.surface_faces[l] += dl;
  return r;
}

ExtractResult extract_sheet(HexMesh& mesh, FaceLabels& labels, Index s, const ExtractOptions& opt) {
  if (labels.size() != mesh.hexes.size())
    throw Error("extract: the labels do not match the mesh (" + std::to_string(labels.size()) +
                " label rows for " + std::to_string(mesh.hexes.size()) + " hexes)");
  const Topology t = build_topology(mesh);
  const Sheets S = primal_sheets(mesh, t);
  return extract_sheet(mesh, labels, t, S, s, opt);
}

ExtractResult extract_sheet(HexMesh& mesh, FaceLabels& labels, const Topology& t, const Sheets& S,
                            Index s, const ExtractOptions& opt) {
  if (labels.size() != mesh.hexes.size())
    throw Error("extract: the labels do not match the mesh (" + std::to_string(labels.size()) +
                " label rows for " + std::to_string(mesh.hexes.size()) + " hexes)");
  if (!opt.verify_globally) {
    // The incremental path on a dynamic copy (O(mesh) to build and compact, once).
    DynamicHexMesh d = make_dynamic(mesh, labels, t, S);
    ExtractResult r = extract_sheet(d, s, opt);
    if (!r.ok()) return r;
    mesh = compact(d, &labels, &r.node_map, &r.hex_map);
    return r;
  }
  // The reference path: the result built in full and validated globally.
  const std::string name = "sheet " + std::to_string(s);
  if (s < 0 || s >= S.count())
    return refuse(ExtractRefusal::NoSuchSheet, name + " does not exist (the mesh has " +
                                                   std::to_string(S.count()) + " sheets)");
  if (std::find(opt.protected_sheets.begin(), opt.protected_sheets.end(), s) !=
          opt.protected_sheets.end() ||
      (opt.is_protected && opt.is_protected(s)))
    return refuse(ExtractRefusal::Protected, name + " is protected");
  if (S.self_intersecting[s])
    return refuse(ExtractRefusal::SelfIntersecting, name + " self-intersects");
  if (S.self_touching[s])
    return refuse(ExtractRefusal::SelfTouching,
                  name + " self-touches (a node is an end of two of its edges)");

  // Merge map: every edge (a, b) of the sheet; the kept end is the one on the
  // lower-dimensional entity (the lower id when equal), at its position or the midpoint.
  const Index nn = mesh.num_nodes();
  std::vector<Index> rep(nn);
  for (Index n = 0; n < nn; ++n) rep[n] = n;
  std::vector<std::pair<Index, Vec3>> moved;
  for (Index e : S.sheet_edges[s]) {
    Index a = t.edges[e][0], b = t.edges[e][1];
    std::vector<int> A = node_entity(mesh, t, labels, a), B = node_entity(mesh, t, labels, b);
    bool a_in_b = std::includes(B.begin(), B.end(), A.begin(), A.end());
    bool b_in_a = std::includes(A.begin(), A.end(), B.begin(), B.end());
    if ((!a_in_b && !b_in_a) || (A.size() >= 3 && B.size() >= 3))
      return refuse(ExtractRefusal::IncompatibleEntities,
                    "edge " + std::to_string(e) + " would merge node " + std::to_string(a) +
                        " (on " + set_text(A) + ") with node " + std::to_string(b) + " (on " +
                        set_text(B) + ")");
    Index keep, gone;
    Vec3 p;
    if (A.size() == B.size()) {
      keep = std::min(a, b);
      gone = std::max(a, b);
      p = (mesh.nodes[a] + mesh.nodes[b]) * 0.5;
    } else {
      keep = A.size() > B.size() ? a : b;
      gone = keep == a ? b : a;
      p = mesh.nodes[keep];
    }
    rep[gone] = keep;
    moved.emplace_back(keep, p);
  }

  // Labels of the glued faces: faces 2g and 2g+1 of every sheet hex (g its group in s).
  FaceLabels lab = labels;
  std::vector<char> removed(mesh.hexes.size(), 0);
  for (Index h : S.sheet_hexes[s]) {
    removed[h] = 1;
    int g = S.hex_sheet[h][0] == s ? 0 : (S.hex_sheet[h][1] == s ? 1 : 2);
    HexFace side[2];
    int merged = kNoLabel;
    bool on_boundary[2];
    for (int k = 0; k < 2; ++k) {
      Index f = t.hex_faces[h][2 * g + k];
      on_boundary[k] = t.face_valence[f] == 1;
      Index nb = t.neighbour(f, h);
      side[k] = nb == kNone ? HexFace{} : HexFace{nb, t.local_face(nb, f)};
    }
    if (on_boundary[0] && on_boundary[1])
      return refuse(ExtractRefusal::CollapsesThinPart,
                    "hex " + std::to_string(h) + " of " + name +
                        " has both faces across the sheet on the boundary: the collapse would "
                        "flatten a one-hex-thick part of the mesh");
    int la = labels[h][2 * g], lb = labels[h][2 * g + 1];
    if (on_boundary[0] != on_boundary[1])
      merged = on_boundary[0] ? la : lb;
    else
      merged = la != kNoLabel ? la : lb;
    for (const HexFace& q : side)
      if (q.hex != kNone) lab[q.hex][q.local] = merged;
  }

  // The new mesh: remaining hexes with merged nodes, nodes compacted in order.
  ExtractResult r;
  r.node_map.assign(nn, kNone);
  HexMesh out;
  for (Index n = 0; n < nn; ++n)
    if (rep[n] == n) r.node_map[n] = out.add_node(mesh.nodes[n]);
  for (auto& [keep, p] : moved) out.nodes[r.node_map[keep]] = p;
  for (Index n = 0; n < nn; ++n) r.node_map[n] = r.node_map[rep[n]];
  r.hex_map.assign(mesh.hexes.size(), kNone);
  FaceLabels out_labels;
  for (Index h = 0; h < mesh.num_hexes(); ++h) {
    if (removed[h]) {
      ++r.removed_hexes;
      continue;
    }
    Hex x = mesh.hexes[h];
    for (Index& n : x) n = r.node_map[n];
    r.hex_map[h] = out.add_hex(x);
    out_labels.push_back(lab[h]);
  }
  if (out.hexes.empty()) return refuse(ExtractRefusal::EmptyResult, name + " holds every hex");

  // Two boundary faces glued into one interior face (the boundary zipped up around the
  // sheet): the faces with a sheet node of the surviving hexes at the sheet, compared after
  // merging; two that coincide and were both on the boundary.
  {
    std::vector<std::pair<std::array<Index, 4>, HexFace>> faces;
    std::vector<char> seen(mesh.hexes.size(), 0);
    for (Index e : S.sheet_edges[s])
      for (Index n : t.edges[e])
        for (Index h : t.node_hexes[n]) {
          if (removed[h] || seen[h]) continue;
          seen[h] = 1;
          for (int f = 0; f < 6; ++f) {
            Index g = t.hex_faces[h][f];
            if (t.face_valence[g] != 1) continue;
            std::array<Index, 4> k;
            for (int i = 0; i < 4; ++i) k[i] = rep[mesh.hexes[h][ref::kFaces[f][i]]];
            std::sort(k.begin(), k.end());
            faces.push_back({k, {h, f}});
          }
        }
    std::sort(faces.begin(), faces.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (size_t i = 1; i < faces.size(); ++i)
      if (faces[i].first == faces[i - 1].first)
        return refuse(ExtractRefusal::GluesBoundary,
                      "collapsing " + name + " would glue boundary faces of hexes " +
                          std::to_string(faces[i - 1].second.hex) + " and " +
                          std::to_string(faces[i].second.hex) + " together");
  }

  // Is the result a valid hex mesh? Checked on the whole result (the reference the
  // properties compare the incremental path with).
  {
    ExtractResult bad = global_checks(labels, t, S, s, out, out_labels, r.hex_map, name);
    if (!bad.ok()) return bad;
  }
  mesh = std::move(out);
  labels = std::move(out_labels);
  return r;
}

}  // namespace funsheet
