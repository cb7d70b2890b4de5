#include "ops/extract.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

#include "dual/sheets.hpp"
#include "mesh/reference_hex.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"
#include "mesh/union_find.hpp"
#include "ops/entity.hpp"
#include "ops/extract_rules.hpp"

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

namespace rules = extract_rules;

ExtractResult refuse(ExtractRefusal r, std::string msg) {
  ExtractResult x;
  x.refusal = r;
  x.message = "extraction refused (" + std::string(to_string(r)) + "): " + std::move(msg);
  return x;
}

ExtractResult refuse_protected(const ExtractOptions& opt, Index s, const std::string& name) {
  const bool listed = std::find(opt.protected_sheets.begin(), opt.protected_sheets.end(), s) !=
                      opt.protected_sheets.end();
  if (listed || (opt.is_protected && opt.is_protected(s))) return refuse(ExtractRefusal::Protected, name + " is protected");
  return {};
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

/// The reference validation: the whole result rebuilt and checked (O(mesh)) by the rules of
/// ops/extract_rules.hpp, in the priority the incremental path uses (degenerate, duplicate,
/// invalid, low valence, sheets merging or vanishing, surfaces lost), so both give the same
/// reason.
ExtractResult global_checks(const FaceLabels& labels, const Topology& t, const Sheets& S, Index s,
                            const HexMesh& out, const FaceLabels& out_labels,
                            const std::vector<Index>& hex_map, const std::string& name) {
  const Topology t2 = build_topology(out);
  const std::vector<Diagnostic> invalid = rules::combinatorial_problems(out, t2, 1);
  if (!invalid.empty())
    return refuse(rules::refusal_for(invalid[0].problem),
                  "collapsing " + name + " would leave an invalid mesh: " + invalid[0].message);
  const std::vector<Index> input_hex = rules::inverse_hex_map(hex_map, out.num_hexes());
  for (Index e : rules::new_low_valence_edges(t, t2, input_hex, 1))
    return refuse(ExtractRefusal::LowValenceEdge,
                  "collapsing " + name + " would leave interior edge (nodes " + std::to_string(t2.edges[e][0]) +
                      ", " + std::to_string(t2.edges[e][1]) + ") in " + std::to_string(t2.edge_hexes[e].size()) +
                      " hexes");
  const Sheets S2 = primal_sheets(out, t2);
  std::vector<char> extracted(S.count(), 0);
  extracted[s] = 1;
  const rules::SheetFates fates = rules::sheet_fates(S, S2, hex_map, extracted, 1);
  for (const auto& x : fates.changes)
    if (!x.split)
      return refuse(ExtractRefusal::MergesSheets, "collapsing " + name + " would merge sheets " +
                                                      std::to_string(x.earlier) + " and " + std::to_string(x.sheet));
  if (!fates.vanished.empty())
    return refuse(ExtractRefusal::RemovesOtherSheet, "collapsing " + name + " would remove sheet " +
                                                         std::to_string(fates.vanished[0]) + " too (all its hexes lie in " +
                                                         name + ")");
  if (S2.count() != S.count() - 1)
    return refuse(ExtractRefusal::MergesSheets, "collapsing " + name + " would leave " + std::to_string(S2.count()) +
                                                    " sheets instead of " + std::to_string(S.count() - 1) +
                                                    " (another sheet would split)");
  const auto lost = rules::lost_surfaces(t, labels, t2, out_labels);
  if (!lost.empty())
    return refuse(ExtractRefusal::SurfaceLost,
                  "collapsing " + name + " would remove every face of surface " + std::to_string(lost.begin()->first));
  return {};
}

// ---- The incremental path: everything below touches the sheet's hexes and the hexes at
// its nodes (their faces and edges) only.

std::array<Index, 2> edge_key(Index u, Index v) { return {std::min(u, v), std::max(u, v)}; }

/// A face of a neighbourhood hex with a sheet node, after the merge.
struct LocalFace {
  std::array<Index, 4> key, cyc;  // sorted nodes; nodes in the hex's order (canonical_face)
  Index hex;
  int local;
};

/// One extraction as the incremental path builds it up: the sheet, its edges and their ends,
/// the merge they make, and the neighbourhood A (the surviving hexes at the sheet's nodes,
/// the only hexes whose nodes change). Each check below fills in what the next ones read.
struct LocalCollapse {
  DynamicHexMesh& d;
  Index s;
  std::string name;
  std::vector<Index> sh;                       // the sheet's hexes, ascending
  std::vector<std::array<Index, 2>> edges;     // its edges (E_e of Def. 3) as node pairs
  std::vector<Index> snodes;                   // their ends, ascending
  std::unordered_map<long long, bool> boundary_memo;
  std::unordered_map<Index, Index> rep;        // merged end: gone -> kept
  std::vector<std::pair<Index, Vec3>> moved;   // kept end -> its new position
  std::unordered_map<long long, int> new_label;  // hex * 6 + local face -> label, pending
  std::vector<Index> A;
  Index neighbourhood = 0;                     // |A| + |sheet|, once A is known
  std::vector<LocalFace> lf;                   // faces of A with a sheet node, by key
  std::vector<const LocalFace*> new_boundary;  // those of them on the boundary after
  std::vector<std::pair<std::array<Index, 2>, Index>> interior_valence;  // region edge -> hexes
  std::map<int, Index> delta;                  // surface label -> change of its face count

  LocalCollapse(DynamicHexMesh& mesh, Index sheet, std::string sheet_name)
      : d(mesh), s(sheet), name(std::move(sheet_name)) {}

  bool in_sheet(Index h) const { return d.hex_sheet[h][0] == s || d.hex_sheet[h][1] == s || d.hex_sheet[h][2] == s; }
  int group_of(Index h) const { return d.hex_sheet[h][0] == s ? 0 : (d.hex_sheet[h][1] == s ? 1 : 2); }
  bool is_snode(Index n) const { return std::binary_search(snodes.begin(), snodes.end(), n); }
  /// Whether a face is on the boundary (before the collapse), asked many times: memoized.
  bool boundary_face(Index h, int f) {
    auto [it, fresh] = boundary_memo.try_emplace(h * 6LL + f, false);
    if (fresh) it->second = d.boundary_face(h, f);
    return it->second;
  }
  Index map_node(Index n) const {
    auto it = rep.find(n);
    return it == rep.end() ? n : it->second;
  }
  Hex mapped(Index h) const {
    Hex x = d.hexes[h];
    for (Index& n : x) n = map_node(n);
    return x;
  }
  int label_after(Index h, int f) const {
    auto it = new_label.find(h * 6LL + f);
    return it == new_label.end() ? d.labels[h][f] : it->second;
  }
  bool touches_sheet(Index h, int f) const {
    for (int k = 0; k < 4; ++k)
      if (is_snode(d.hexes[h][ref::kFaces[f][k]])) return true;
    return false;
  }
  /// A boundary face without a sheet node is unchanged by the collapse.
  bool unchanged_boundary_face(Index h, int f) { return !touches_sheet(h, f) && boundary_face(h, f); }
  ExtractResult refuse(ExtractRefusal why, std::string msg) const {
    ExtractResult x = funsheet::refuse(why, std::move(msg));
    x.neighbourhood_hexes = neighbourhood;
    return x;
  }
  ExtractResult invalid(ExtractRefusal why, const std::string& what) const {
    return refuse(why, "collapsing " + name + " would leave an invalid mesh: " + what);
  }
};

ExtractResult check_not_self_intersecting(LocalCollapse& c) {
  c.sh = c.d.sheet_hexes[c.s];
  std::sort(c.sh.begin(), c.sh.end());  // the order the global path visits them in
  for (Index h : c.sh)
    if ((c.d.hex_sheet[h][0] == c.s) + (c.d.hex_sheet[h][1] == c.s) + (c.d.hex_sheet[h][2] == c.s) > 1)
      return refuse(ExtractRefusal::SelfIntersecting, c.name + " self-intersects");
  return {};
}

/// The sheet's edges (the group-g edges of its hexes) and their ends; no node is an end of
/// two of them.
ExtractResult check_not_self_touching(LocalCollapse& c) {
  for (Index h : c.sh) {
    const int g = c.group_of(h);
    for (int k = 0; k < 4; ++k) {
      const auto& e = ref::kEdges[4 * g + k];
      c.edges.push_back(edge_key(c.d.hexes[h][e[0]], c.d.hexes[h][e[1]]));
    }
  }
  std::sort(c.edges.begin(), c.edges.end());
  c.edges.erase(std::unique(c.edges.begin(), c.edges.end()), c.edges.end());
  for (const auto& e : c.edges) c.snodes.insert(c.snodes.end(), e.begin(), e.end());
  std::sort(c.snodes.begin(), c.snodes.end());
  if (std::adjacent_find(c.snodes.begin(), c.snodes.end()) != c.snodes.end())
    return refuse(ExtractRefusal::SelfTouching, c.name + " self-touches (a node is an end of two of its edges)");
  return {};
}

/// The merge (as on a HexMesh): per edge, the kept end is on the lower-dimensional entity,
/// the lower id when equal, at its position or the midpoint (docs/operations.md).
ExtractResult plan_merges(LocalCollapse& c) {
  auto entity = [&](Index n) {  // ops/entity.hpp's node_entity on the dynamic mesh
    return boundary_labels_at(c.d.hexes, c.d.node_hexes[n], c.d.labels, n,
                              [&](Index h, int f) { return c.boundary_face(h, f); });
  };
  for (const auto& [a, b] : c.edges) {
    const std::vector<int> A = entity(a), B = entity(b);
    if (!rules::may_merge(A, B))
      return refuse(ExtractRefusal::IncompatibleEntities,
                    "an edge would merge node " + std::to_string(a) + " (on " + rules::entity_text(A) +
                        ") with node " + std::to_string(b) + " (on " + rules::entity_text(B) + ")");
    const Index keep = A.size() >= B.size() ? a : b;
    c.rep[keep == a ? b : a] = keep;
    c.moved.emplace_back(keep, A.size() == B.size() ? (c.d.nodes[a] + c.d.nodes[b]) * 0.5 : c.d.nodes[keep]);
  }
  return {};
}

/// The labels of each collapsed hex's two glued faces, carried to the faces across them.
ExtractResult carry_glued_labels(LocalCollapse& c) {
  for (Index h : c.sh) {
    const int g = c.group_of(h);
    HexFace side[2];
    for (int k = 0; k < 2; ++k) side[k] = c.d.across(h, 2 * g + k);
    const bool on_boundary[2] = {side[0].hex == kNone, side[1].hex == kNone};
    if (on_boundary[0] && on_boundary[1])
      return refuse(ExtractRefusal::CollapsesThinPart, rules::thin_part_message(h, c.name, "collapse"));
    const int merged = rules::glued_label(c.d.labels[h][2 * g], on_boundary[0], c.d.labels[h][2 * g + 1], on_boundary[1]);
    for (const HexFace& q : side)
      if (q.hex != kNone) c.new_label[q.hex * 6LL + q.local] = merged;
  }
  if (c.d.live_hexes == static_cast<Index>(c.sh.size()))
    return refuse(ExtractRefusal::EmptyResult, c.name + " holds every hex");
  return {};
}

void find_neighbourhood(LocalCollapse& c) {
  for (Index n : c.snodes)
    for (Index h : c.d.node_hexes[n])
      if (!c.in_sheet(h)) c.A.push_back(h);
  std::sort(c.A.begin(), c.A.end());
  c.A.erase(std::unique(c.A.begin(), c.A.end()), c.A.end());
  c.neighbourhood = static_cast<Index>(c.A.size() + c.sh.size());
}

/// Two boundary faces of A glued into one interior face.
ExtractResult check_glued_boundary(LocalCollapse& c) {
  rules::KeyedFaces faces;
  for (Index h : c.A)
    for (int f = 0; f < 6; ++f) {
      if (!c.boundary_face(h, f)) continue;
      std::array<Index, 4> k;
      for (int j = 0; j < 4; ++j) k[j] = c.map_node(c.d.hexes[h][ref::kFaces[f][j]]);
      std::sort(k.begin(), k.end());
      faces.push_back({k, h});
    }
  for (size_t i : rules::glued_boundary_faces(faces, 1))
    return c.refuse(ExtractRefusal::GluesBoundary, "collapsing " + c.name + " would glue boundary faces of hexes " +
                                                       std::to_string(faces[i - 1].second) + " and " +
                                                       std::to_string(faces[i].second) + " together");
  return {};
}

/// Hexes of A listing a node twice, or two of them on the same nodes.
ExtractResult check_degenerate_and_duplicate(LocalCollapse& c) {
  std::vector<std::pair<Hex, Index>> keys;
  for (Index h : c.A) {
    Hex k = c.mapped(h);
    std::sort(k.begin(), k.end());
    if (auto twice = std::adjacent_find(k.begin(), k.end()); twice != k.end())
      return c.invalid(ExtractRefusal::DegenerateHex,
                       "hex " + std::to_string(h) + " would list node " + std::to_string(*twice) + " twice");
    keys.emplace_back(k, h);
  }
  std::sort(keys.begin(), keys.end());
  for (size_t i = 1; i < keys.size(); ++i)
    if (keys[i].first == keys[i - 1].first)
      return c.invalid(ExtractRefusal::DuplicateHex, "hexes " + std::to_string(keys[i - 1].second) + " and " +
                                                         std::to_string(keys[i].second) + " would have the same nodes");
  return {};
}

/// The faces of A with a sheet node: none in three hexes, the two hexes at one traversing it
/// in opposite directions; those in one hex are the new boundary faces.
ExtractResult check_faces(LocalCollapse& c) {
  for (Index h : c.A) {
    const Hex x = c.mapped(h);
    for (int f = 0; f < 6; ++f) {
      if (!c.touches_sheet(h, f)) continue;
      std::array<Index, 4> q;
      for (int k = 0; k < 4; ++k) q[k] = x[ref::kFaces[f][k]];
      std::array<Index, 4> key = q;
      std::sort(key.begin(), key.end());
      c.lf.push_back({key, canonical_face(q), h, f});
    }
  }
  auto& lf = c.lf;
  std::sort(lf.begin(), lf.end(), [](const LocalFace& a, const LocalFace& b) { return a.key < b.key; });
  for (size_t i = 0; i < lf.size();) {
    size_t j = i;
    while (j < lf.size() && lf[j].key == lf[i].key) ++j;
    if (j - i > 2)
      return c.invalid(ExtractRefusal::InvalidResult, "a face would be shared by " + std::to_string(j - i) + " hexes");
    if (j - i == 2) {
      const auto& a = lf[i].cyc;
      const auto& b = lf[i + 1].cyc;
      if (!(a[0] == b[0] && a[1] == b[3] && a[2] == b[2] && a[3] == b[1]))
        return c.invalid(ExtractRefusal::InvalidResult, "hexes " + std::to_string(lf[i].hex) + " and " +
                                                            std::to_string(lf[i + 1].hex) +
                                                            " would traverse their shared face in the same direction");
    } else {
      c.new_boundary.push_back(&lf[i]);
    }
    i = j;
  }
  return {};
}

/// Local edge of hex h joining nodes e (a sorted pair), -1 when h has none.
int local_edge_of(const DynamicHexMesh& d, Index h, const std::array<Index, 2>& e) {
  for (int k = 0; k < 12; ++k)
    if (edge_key(d.hexes[h][ref::kEdges[k][0]], d.hexes[h][ref::kEdges[k][1]]) == e) return k;
  return -1;
}

/// Per edge of the region's faces: its boundary quads after the collapse (a boundary edge in
/// exactly 2) and, for an interior edge, its hexes (checked by check_low_valence).
ExtractResult check_boundary_edges(LocalCollapse& c) {
  std::map<std::array<Index, 2>, int> bcount;  // new boundary quads at each edge
  for (const LocalFace* f : c.new_boundary)
    for (int k = 0; k < 4; ++k) ++bcount[edge_key(f->cyc[k], f->cyc[(k + 1) % 4])];
  std::set<std::array<Index, 2>> region_edges;
  for (const LocalFace& f : c.lf)
    for (int k = 0; k < 4; ++k) region_edges.insert(edge_key(f.cyc[k], f.cyc[(k + 1) % 4]));
  std::map<std::array<Index, 2>, int> hex_count;  // hexes of A at each (mapped) edge
  for (Index h : c.A) {
    const Hex x = c.mapped(h);
    for (int e = 0; e < 12; ++e) ++hex_count[edge_key(x[ref::kEdges[e][0]], x[ref::kEdges[e][1]])];
  }
  for (const auto& e : region_edges) {
    auto bc = bcount.find(e);
    int boundary = bc == bcount.end() ? 0 : bc->second;
    Index hexes = 0;
    if (c.is_snode(e[0]) || c.is_snode(e[1])) {
      hexes = hex_count[e];
    } else {
      // An edge off the sheet: its hexes are unchanged; add its unchanged boundary quads.
      for (Index h : c.d.node_hexes[e[0]]) {
        const int le = local_edge_of(c.d, h, e);
        if (le < 0) continue;
        ++hexes;
        for (int f : ref::edge_faces(le)) boundary += c.unchanged_boundary_face(h, f);
      }
    }
    if (boundary != 0 && boundary != 2)
      return c.invalid(ExtractRefusal::InvalidResult, "boundary edge (nodes " + std::to_string(e[0]) + ", " +
                                                          std::to_string(e[1]) + ") would lie in " +
                                                          std::to_string(boundary) + " boundary quads");
    if (boundary == 0) c.interior_valence.emplace_back(e, hexes);
  }
  return {};
}

/// Pinched boundary nodes: the boundary quads at every node of the region's faces form one
/// fan (quads sharing an edge at the node).
ExtractResult check_pinched_nodes(LocalCollapse& c) {
  std::set<Index> region_nodes;
  for (const LocalFace& f : c.lf) region_nodes.insert(f.cyc.begin(), f.cyc.end());
  for (Index n : region_nodes) {
    std::vector<std::array<Index, 2>> links;  // the two neighbours of n in each quad
    auto add = [&](const std::array<Index, 4>& q) {
      for (int k = 0; k < 4; ++k)
        if (q[k] == n) links.push_back({q[(k + 3) % 4], q[(k + 1) % 4]});
    };
    for (const LocalFace* f : c.new_boundary)
      if (std::find(f->cyc.begin(), f->cyc.end(), n) != f->cyc.end()) add(f->cyc);
    if (!c.is_snode(n))
      for (Index h : c.d.node_hexes[n])
        for (int f = 0; f < 6; ++f) {
          std::array<Index, 4> q;
          for (int k = 0; k < 4; ++k) q[k] = c.d.hexes[h][ref::kFaces[f][k]];
          if (std::find(q.begin(), q.end(), n) != q.end() && c.unchanged_boundary_face(h, f)) add(q);
        }
    if (links.size() < 2) continue;
    UnionFind fans(links.size());
    for (size_t i = 0; i < links.size(); ++i)
      for (size_t j = i + 1; j < links.size(); ++j)
        if (links[i][0] == links[j][0] || links[i][0] == links[j][1] || links[i][1] == links[j][0] ||
            links[i][1] == links[j][1])
          fans.join(static_cast<Index>(i), static_cast<Index>(j));
    size_t comps = 0;
    for (size_t i = 0; i < links.size(); ++i) comps += fans.find(static_cast<Index>(i)) == static_cast<Index>(i);
    if (comps > 1)
      return c.invalid(ExtractRefusal::InvalidResult,
                       "boundary node " + std::to_string(n) + " would be pinched (" + std::to_string(comps) + " fans)");
  }
  return {};
}

/// Interior edges in fewer than 3 hexes, unless the input already had the edge so (a doublet
/// of the input left as it was: input_had_low_valence_edge's rule, locally).
ExtractResult check_low_valence(LocalCollapse& c) {
  // Edge (u, v)'s hex count before the collapse, 0 when it is a boundary edge.
  auto input_interior_valence = [&](Index u, Index v) -> Index {
    Index hexes = 0;
    for (Index h : c.d.node_hexes[u]) {
      const int le = local_edge_of(c.d, h, edge_key(u, v));
      if (le < 0) continue;
      ++hexes;
      for (int f : ref::edge_faces(le))
        if (c.boundary_face(h, f)) return 0;
    }
    return hexes;
  };
  auto input_had = [&](const std::array<Index, 2>& e, Index hexes) {
    if (!c.is_snode(e[0]) && !c.is_snode(e[1])) return true;  // off the sheet: unchanged
    for (Index h : c.A)
      for (int k = 0; k < 12; ++k) {
        const Index u = c.d.hexes[h][ref::kEdges[k][0]], v = c.d.hexes[h][ref::kEdges[k][1]];
        if (edge_key(c.map_node(u), c.map_node(v)) != e) continue;
        const Index before = input_interior_valence(u, v);
        if (before > 0 && before <= hexes) return true;
      }
    return false;
  };
  for (const auto& [e, hexes] : c.interior_valence)
    if (hexes < 3 && !input_had(e, hexes))
      return c.refuse(ExtractRefusal::LowValenceEdge, "collapsing " + c.name + " would leave interior edge (nodes " +
                                                          std::to_string(e[0]) + ", " + std::to_string(e[1]) + ") in " +
                                                          std::to_string(hexes) + " hexes");
  return {};
}

/// Other sheets merging (two edges of different sheets becoming one edge) or vanishing.
ExtractResult check_other_sheets(LocalCollapse& c) {
  std::map<std::array<Index, 2>, Index> edge_sheet;
  for (Index h : c.A) {
    const Hex x = c.mapped(h);
    for (int e = 0; e < 12; ++e) {
      const Index sheet_of_edge = c.d.hex_sheet[h][ref::edge_group(e)];
      auto [it, fresh] = edge_sheet.try_emplace(edge_key(x[ref::kEdges[e][0]], x[ref::kEdges[e][1]]), sheet_of_edge);
      if (!fresh && it->second != sheet_of_edge)
        return c.refuse(ExtractRefusal::MergesSheets, "collapsing " + c.name + " would merge sheets " +
                                                          std::to_string(it->second) + " and " +
                                                          std::to_string(sheet_of_edge));
    }
  }
  // A sheet crossing s survives iff one of its edges does; its surviving hexes next to s are
  // in A (all nodes of s's hexes are sheet nodes), so A's edges tell.
  std::set<Index> alive;
  for (auto& [key, other] : edge_sheet) alive.insert(other);
  for (Index h : c.sh)
    for (int g = 0; g < 3; ++g) {
      const Index o = c.d.hex_sheet[h][g];
      if (o != c.s && !alive.count(o))
        return c.refuse(ExtractRefusal::RemovesOtherSheet, "collapsing " + c.name + " would remove sheet " +
                                                               std::to_string(o) + " too (all its hexes lie in " +
                                                               c.name + ")");
    }
  return {};
}

/// Surfaces: the boundary faces with a sheet node are replaced by the new boundary faces; a
/// surface label must keep at least one face.
ExtractResult check_surfaces(LocalCollapse& c) {
  std::vector<Index> at;  // every hex at a sheet node (A and the sheet's hexes)
  for (Index n : c.snodes) at.insert(at.end(), c.d.node_hexes[n].begin(), c.d.node_hexes[n].end());
  std::sort(at.begin(), at.end());
  at.erase(std::unique(at.begin(), at.end()), at.end());
  for (Index h : at)
    for (int f = 0; f < 6; ++f)
      if (is_surface_label(c.d.labels[h][f]) && c.touches_sheet(h, f) && c.boundary_face(h, f))
        --c.delta[c.d.labels[h][f]];
  for (const LocalFace* f : c.new_boundary) {
    const int l = c.label_after(f->hex, f->local);
    if (is_surface_label(l)) ++c.delta[l];
  }
  for (auto [l, dl] : c.delta) {
    auto it = c.d.surface_faces.find(l);
    const Index before = it == c.d.surface_faces.end() ? 0 : it->second;
    if (before > 0 && before + dl <= 0)
      return c.refuse(ExtractRefusal::SurfaceLost,
                      "collapsing " + c.name + " would remove every face of surface " + std::to_string(l));
  }
  return {};
}

void erase_value(std::vector<Index>& v, Index x) {
  auto it = std::find(v.begin(), v.end(), x);
  if (it != v.end()) {
    *it = v.back();
    v.pop_back();
  }
}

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

/// The collapse itself: removes the sheet's hexes, merges the ends, carries the labels.
ExtractResult apply(LocalCollapse& c) {
  DynamicHexMesh& d = c.d;
  ExtractResult r;
  r.neighbourhood_hexes = c.neighbourhood;
  for (Index h : c.sh) {
    d.hex_alive[h] = 0;
    --d.live_hexes;
    for (Index n : d.hexes[h]) erase_value(d.node_hexes[n], h);
    unlink_from_sheets(d, h);
  }
  r.removed_hexes = static_cast<Index>(c.sh.size());
  r.removed = c.sh;
  for (auto& [key, l] : c.new_label) d.labels[key / 6][key % 6] = l;
  for (auto& [gone, keep] : c.rep) {
    for (Index h : d.node_hexes[gone]) {
      std::replace(d.hexes[h].begin(), d.hexes[h].end(), gone, keep);
      d.node_hexes[keep].push_back(h);
    }
    d.node_hexes[gone].clear();
    d.node_rep[gone] = keep;
    r.merged.emplace_back(gone, keep);
  }
  for (auto& [keep, p] : c.moved) d.nodes[keep] = p;
  for (auto [l, dl] : c.delta) d.surface_faces[l] += dl;
  return r;
}

}  // namespace

ExtractResult extract_sheet(DynamicHexMesh& d, Index s, const ExtractOptions& opt) {
  const std::string name = "sheet " + std::to_string(s);
  if (!d.sheet_alive(s))
    return refuse(ExtractRefusal::NoSuchSheet, name + " does not exist (the mesh has " + std::to_string(d.live_sheets) +
                                                   " sheets, ids below " + std::to_string(d.num_sheet_ids()) + ")");
  if (ExtractResult r = refuse_protected(opt, s, name); !r.ok()) return r;
  LocalCollapse c(d, s, name);
  // The checks before the neighbourhood is known, then those on it, by the priority
  // global_checks uses: degenerate, duplicate, invalid (faces, boundary edges, pinches), low
  // valence, sheets, surfaces.
  for (auto check : {check_not_self_intersecting, check_not_self_touching, plan_merges, carry_glued_labels})
    if (ExtractResult r = check(c); !r.ok()) return r;
  find_neighbourhood(c);
  for (auto check : {check_glued_boundary, check_degenerate_and_duplicate, check_faces, check_boundary_edges,
                     check_pinched_nodes, check_low_valence, check_other_sheets, check_surfaces})
    if (ExtractResult r = check(c); !r.ok()) return r;
  return apply(c);
}

ExtractResult extract_sheet(HexMesh& mesh, FaceLabels& labels, Index s, const ExtractOptions& opt) {
  require_labels_match(mesh, labels, "extract");
  const Topology t = build_topology(mesh);
  const Sheets S = primal_sheets(mesh, t);
  return extract_sheet(mesh, labels, t, S, s, opt);
}

namespace {

/// The reference path's result, built in full before it is validated.
struct GlobalCollapse {
  std::vector<Index> rep;                      // node -> the node it merges into (itself if kept)
  std::vector<std::pair<Index, Vec3>> moved;   // kept end -> its new position
  FaceLabels lab;                              // the input's labels with the glued faces' carried
  std::vector<char> removed;                   // per hex: in the sheet
  HexMesh out;
  FaceLabels out_labels;
};

/// Merge map: every edge (a, b) of the sheet; the kept end is the one on the
/// lower-dimensional entity (the lower id when equal), at its position or the midpoint.
ExtractResult plan_merges(const HexMesh& mesh, const FaceLabels& labels, const Topology& t, const Sheets& S, Index s,
                          GlobalCollapse& c) {
  c.rep.resize(mesh.num_nodes());
  std::iota(c.rep.begin(), c.rep.end(), 0);
  for (Index e : S.sheet_edges[s]) {
    const Index a = t.edges[e][0], b = t.edges[e][1];
    const std::vector<int> A = node_entity(mesh, t, labels, a), B = node_entity(mesh, t, labels, b);
    if (!rules::may_merge(A, B))
      return refuse(ExtractRefusal::IncompatibleEntities,
                    "edge " + std::to_string(e) + " would merge node " + std::to_string(a) + " (on " +
                        rules::entity_text(A) + ") with node " + std::to_string(b) + " (on " + rules::entity_text(B) +
                        ")");
    if (A.size() == B.size()) {
      c.rep[std::max(a, b)] = std::min(a, b);
      c.moved.emplace_back(std::min(a, b), (mesh.nodes[a] + mesh.nodes[b]) * 0.5);
    } else {
      const Index keep = A.size() > B.size() ? a : b;
      c.rep[keep == a ? b : a] = keep;
      c.moved.emplace_back(keep, mesh.nodes[keep]);
    }
  }
  return {};
}

/// Labels of the glued faces: faces 2g and 2g+1 of every sheet hex (g its group in s).
ExtractResult carry_glued_labels(const FaceLabels& labels, const Topology& t, const Sheets& S, Index s,
                                 const std::string& name, GlobalCollapse& c) {
  c.lab = labels;
  c.removed.assign(labels.size(), 0);
  for (Index h : S.sheet_hexes[s]) {
    c.removed[h] = 1;
    const int g = S.hex_sheet[h][0] == s ? 0 : (S.hex_sheet[h][1] == s ? 1 : 2);
    HexFace side[2];
    bool on_boundary[2];
    for (int k = 0; k < 2; ++k) {
      const Index f = t.hex_faces[h][2 * g + k];
      on_boundary[k] = t.face_valence[f] == 1;
      const Index nb = t.neighbour(f, h);
      side[k] = nb == kNone ? HexFace{} : HexFace{nb, t.local_face(nb, f)};
    }
    if (on_boundary[0] && on_boundary[1])
      return refuse(ExtractRefusal::CollapsesThinPart, rules::thin_part_message(h, name, "collapse"));
    const int merged = rules::glued_label(labels[h][2 * g], on_boundary[0], labels[h][2 * g + 1], on_boundary[1]);
    for (const HexFace& q : side)
      if (q.hex != kNone) c.lab[q.hex][q.local] = merged;
  }
  return {};
}

/// The new mesh: remaining hexes with merged nodes, nodes compacted in order.
void build_result(const HexMesh& mesh, GlobalCollapse& c, ExtractResult& r) {
  const Index nn = mesh.num_nodes();
  r.node_map.assign(nn, kNone);
  for (Index n = 0; n < nn; ++n)
    if (c.rep[n] == n) r.node_map[n] = c.out.add_node(mesh.nodes[n]);
  for (auto& [keep, p] : c.moved) c.out.nodes[r.node_map[keep]] = p;
  for (Index n = 0; n < nn; ++n) r.node_map[n] = r.node_map[c.rep[n]];
  r.hex_map.assign(mesh.hexes.size(), kNone);
  for (Index h = 0; h < mesh.num_hexes(); ++h) {
    if (c.removed[h]) {
      ++r.removed_hexes;
      continue;
    }
    Hex x = mesh.hexes[h];
    for (Index& n : x) n = r.node_map[n];
    r.hex_map[h] = c.out.add_hex(x);
    c.out_labels.push_back(c.lab[h]);
  }
}

/// Two boundary faces glued into one interior face (the boundary zipped up around the sheet):
/// the boundary faces of the surviving hexes at the sheet, compared after merging.
ExtractResult check_glued_boundary(const HexMesh& mesh, const Topology& t, const Sheets& S, Index s,
                                   const std::string& name, const GlobalCollapse& c) {
  rules::KeyedFaces faces;
  std::vector<char> seen(mesh.hexes.size(), 0);
  for (Index e : S.sheet_edges[s])
    for (Index n : t.edges[e])
      for (Index h : t.node_hexes[n]) {
        if (c.removed[h] || seen[h]) continue;
        seen[h] = 1;
        for (int f = 0; f < 6; ++f) {
          if (t.face_valence[t.hex_faces[h][f]] != 1) continue;
          std::array<Index, 4> k;
          for (int i = 0; i < 4; ++i) k[i] = c.rep[mesh.hexes[h][ref::kFaces[f][i]]];
          std::sort(k.begin(), k.end());
          faces.push_back({k, h});
        }
      }
  for (size_t i : rules::glued_boundary_faces(faces, 1))
    return refuse(ExtractRefusal::GluesBoundary, "collapsing " + name + " would glue boundary faces of hexes " +
                                                     std::to_string(faces[i - 1].second) + " and " +
                                                     std::to_string(faces[i].second) + " together");
  return {};
}

}  // namespace

ExtractResult extract_sheet(HexMesh& mesh, FaceLabels& labels, const Topology& t, const Sheets& S,
                            Index s, const ExtractOptions& opt) {
  require_labels_match(mesh, labels, "extract");
  if (!opt.verify_globally) {
    // The incremental path on a dynamic copy (O(mesh) to build and compact, once).
    DynamicHexMesh d = make_dynamic(mesh, labels, t, S);
    ExtractResult r = extract_sheet(d, s, opt);
    if (!r.ok()) return r;
    mesh = compact(d, &labels, &r.node_map, &r.hex_map);
    return r;
  }
  // The reference path: the result built in full and validated globally (the reference the
  // properties compare the incremental path with).
  const std::string name = "sheet " + std::to_string(s);
  if (s < 0 || s >= S.count())
    return refuse(ExtractRefusal::NoSuchSheet, name + " does not exist (the mesh has " +
                                                   std::to_string(S.count()) + " sheets)");
  if (ExtractResult r = refuse_protected(opt, s, name); !r.ok()) return r;
  if (S.self_intersecting[s]) return refuse(ExtractRefusal::SelfIntersecting, name + " self-intersects");
  if (S.self_touching[s])
    return refuse(ExtractRefusal::SelfTouching, name + " self-touches (a node is an end of two of its edges)");
  GlobalCollapse c;
  if (ExtractResult r = plan_merges(mesh, labels, t, S, s, c); !r.ok()) return r;
  if (ExtractResult r = carry_glued_labels(labels, t, S, s, name, c); !r.ok()) return r;
  ExtractResult r;
  build_result(mesh, c, r);
  if (c.out.hexes.empty()) return refuse(ExtractRefusal::EmptyResult, name + " holds every hex");
  if (ExtractResult bad = check_glued_boundary(mesh, t, S, s, name, c); !bad.ok()) return bad;
  if (ExtractResult bad = global_checks(labels, t, S, s, c.out, c.out_labels, r.hex_map, name); !bad.ok()) return bad;
  mesh = std::move(c.out);
  labels = std::move(c.out_labels);
  return r;
}

}  // namespace funsheet
