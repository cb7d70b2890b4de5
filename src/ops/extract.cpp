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

ExtractResult global_checks(const HexMesh& mesh, const FaceLabels& labels, const Topology& t,
                            const Sheets& S, const HexMesh& out, const FaceLabels& out_labels,
                            const std::string& name) {
  const Topology t2 = build_topology(out);
  for (const Diagnostic& d : validate(out, t2, 1)) {
    if (!is_combinatorial(d.problem)) continue;
    ExtractRefusal why = d.problem == Problem::RepeatedNode   ? ExtractRefusal::DegenerateHex
                         : d.problem == Problem::DuplicateHex ? ExtractRefusal::DuplicateHex
                                                              : ExtractRefusal::InvalidResult;
    return refuse(why, "collapsing " + name + " would leave an invalid mesh: " + d.message);
  }
  for (Index e = 0; e < t2.num_edges(); ++e)
    if (!t2.is_boundary_edge[e] && t2.edge_hexes[e].size() < 3)
      return refuse(ExtractRefusal::LowValenceEdge,
                    "collapsing " + name + " would leave interior edge (nodes " +
                        std::to_string(t2.edges[e][0]) + ", " + std::to_string(t2.edges[e][1]) +
                        ") in " + std::to_string(t2.edge_hexes[e].size()) + " hexes");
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
  {
    Sheets S2 = primal_sheets(out, t2);
    if (S2.count() != S.count() - 1)
      return refuse(ExtractRefusal::MergesSheets,
                    "collapsing " + name + " would leave " + std::to_string(S2.count()) +
                        " sheets instead of " + std::to_string(S.count() - 1) +
                        " (other sheets would merge or vanish)");
  }
  return {};
}

/// The validity checks of the result restricted to what the collapse can change: the
/// surviving hexes at an end of a sheet edge (A), their faces with such a node, and the
/// boundary around them (DESIGN §4's list; the same verdicts as global_checks).
ExtractResult local_checks(const HexMesh& mesh, const Topology& t, const Sheets& S, Index s,
                           const std::vector<Index>& rep, const std::vector<char>& removed,
                           const FaceLabels& labels, const FaceLabels& lab, const std::string& name) {
  auto mesh_labels_of = [&](Index h, int f) { return labels[h][f]; };
  auto fail = [&](ExtractRefusal r, const std::string& what) {
    return refuse(r, "collapsing " + name + " would leave an invalid mesh: " + what);
  };
  // Sheet nodes (ends of the sheet's edges) and the region A.
  std::vector<Index> snodes;
  for (Index e : S.sheet_edges[s]) snodes.insert(snodes.end(), t.edges[e].begin(), t.edges[e].end());
  std::sort(snodes.begin(), snodes.end());
  snodes.erase(std::unique(snodes.begin(), snodes.end()), snodes.end());
  auto is_snode = [&](Index n) { return std::binary_search(snodes.begin(), snodes.end(), n); };
  std::vector<Index> A;
  for (Index n : snodes)
    for (Index h : t.node_hexes[n])
      if (!removed[h]) A.push_back(h);
  std::sort(A.begin(), A.end());
  A.erase(std::unique(A.begin(), A.end()), A.end());
  if (static_cast<Index>(std::count(removed.begin(), removed.end(), 1)) == mesh.num_hexes())
    return refuse(ExtractRefusal::EmptyResult, name + " holds every hex");
  auto mapped = [&](Index h) {
    Hex x = mesh.hexes[h];
    for (Index& n : x) n = rep[n];
    return x;
  };
  // Degenerate and duplicate hexes.
  std::vector<std::pair<Hex, Index>> keys;
  for (Index h : A) {
    Hex x = mapped(h), k = x;
    std::sort(k.begin(), k.end());
    if (std::adjacent_find(k.begin(), k.end()) != k.end())
      return refuse(ExtractRefusal::DegenerateHex,
                    "collapsing " + name + " would leave an invalid mesh: hex " + std::to_string(h) +
                        " would list node " + std::to_string(*std::adjacent_find(k.begin(), k.end())) + " twice");
    keys.emplace_back(k, h);
  }
  std::sort(keys.begin(), keys.end());
  for (size_t i = 1; i < keys.size(); ++i)
    if (keys[i].first == keys[i - 1].first)
      return refuse(ExtractRefusal::DuplicateHex, "collapsing " + name +
                                                      " would leave an invalid mesh: hexes " +
                                                      std::to_string(keys[i - 1].second) + " and " +
                                                      std::to_string(keys[i].second) + " would have the same nodes");
  // Faces of A with a merged node: valence, orientation, and the new boundary faces.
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
        Index o = mesh.hexes[h][ref::kFaces[f][k]];
        touched = touched || is_snode(o);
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
  std::vector<std::array<Index, 4>> local_keys;  // every local face, once
  for (size_t i = 0; i < lf.size();) {
    size_t j = i;
    while (j < lf.size() && lf[j].key == lf[i].key) ++j;
    local_keys.push_back(lf[i].key);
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
  // Old boundary faces without a sheet node are unchanged by the collapse.
  auto unchanged_boundary_face = [&](Index f) {
    if (t.face_valence[f] != 1) return false;
    for (Index n : t.faces[f])
      if (is_snode(n)) return false;
    return true;
  };
  // Boundary edges around the region: each in exactly 0 or 2 boundary quads; interior edges
  // in at least 3 hexes.
  std::map<std::array<Index, 2>, int> bcount;
  for (const LocalFace* f : new_boundary)
    for (int k = 0; k < 4; ++k) {
      Index u = f->cyc[k], v = f->cyc[(k + 1) % 4];
      ++bcount[{std::min(u, v), std::max(u, v)}];
    }
  std::set<std::array<Index, 2>> region_edges;
  for (const LocalFace& f : lf)
    for (int k = 0; k < 4; ++k) {
      Index u = f.cyc[k], v = f.cyc[(k + 1) % 4];
      region_edges.insert({std::min(u, v), std::max(u, v)});
    }
  // Hexes of A around each region edge with a merged node.
  std::map<std::array<Index, 2>, int> hex_count;
  for (Index h : A) {
    Hex x = mapped(h);
    for (int e = 0; e < 12; ++e) {
      Index u = x[ref::kEdges[e][0]], v = x[ref::kEdges[e][1]];
      ++hex_count[{std::min(u, v), std::max(u, v)}];
    }
  }
  for (const auto& e : region_edges) {
    int boundary = bcount.count(e) ? bcount[e] : 0;
    bool merged = is_snode(e[0]) || is_snode(e[1]);
    Index hexes = 0;
    if (merged) {
      hexes = hex_count[e];
    } else {
      Index oe = find_edge(mesh, t, e[0], e[1]);
      if (oe == kNone) continue;
      hexes = static_cast<Index>(t.edge_hexes[oe].size());
      std::set<Index> fs;
      for (Index h : t.edge_hexes[oe]) {
        int le = t.local_edge(h, oe);
        for (int f : ref::edge_faces(le))
          if (unchanged_boundary_face(t.hex_faces[h][f])) fs.insert(t.hex_faces[h][f]);
      }
      boundary += static_cast<int>(fs.size());
    }
    if (boundary != 0 && boundary != 2)
      return fail(ExtractRefusal::InvalidResult, "boundary edge (nodes " + std::to_string(e[0]) + ", " +
                                                     std::to_string(e[1]) + ") would lie in " +
                                                     std::to_string(boundary) + " boundary quads");
    if (boundary == 0 && hexes < 3)
      return refuse(ExtractRefusal::LowValenceEdge,
                    "collapsing " + name + " would leave interior edge (nodes " + std::to_string(e[0]) +
                        ", " + std::to_string(e[1]) + ") in " + std::to_string(hexes) + " hexes");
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
    if (!is_snode(n)) {
      std::set<Index> seen;
      for (Index h : t.node_hexes[n])
        for (int f = 0; f < 6; ++f) {
          Index g = t.hex_faces[h][f];
          const auto& q = t.faces[g];
          if (std::find(q.begin(), q.end(), n) == q.end() || !unchanged_boundary_face(g) ||
              !seen.insert(g).second)
            continue;
          add(q);
        }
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
  // Other sheets merging: two edges of different sheets becoming one edge.
  {
    std::map<std::array<Index, 2>, Index> edge_sheet;
    for (Index h : A) {
      Hex x = mapped(h);
      for (int e = 0; e < 12; ++e) {
        Index u = x[ref::kEdges[e][0]], v = x[ref::kEdges[e][1]];
        Index sh = S.edge_sheet[t.hex_edges[h][e]];
        auto [it, fresh] = edge_sheet.try_emplace({std::min(u, v), std::max(u, v)}, sh);
        if (!fresh && it->second != sh)
          return refuse(ExtractRefusal::MergesSheets,
                        "collapsing " + name + " would merge sheets " + std::to_string(it->second) +
                            " and " + std::to_string(sh));
      }
    }
    // A sheet crossing s survives iff one of its edges does; its surviving hexes next to s
    // are in A (all nodes of s's hexes are sheet nodes), so A's edges tell.
    std::set<Index> alive;
    for (auto& [key, sh] : edge_sheet) alive.insert(sh);
    for (Index h : S.sheet_hexes[s])
      for (int g = 0; g < 3; ++g) {
        Index o = S.hex_sheet[h][g];
        if (o != s && !alive.count(o))
          return refuse(ExtractRefusal::RemovesOtherSheet,
                        "collapsing " + name + " would remove sheet " + std::to_string(o) +
                            " too (all its hexes lie in " + name + ")");
      }
  }
  // Surfaces: a surface label of a changed boundary face must keep a face somewhere.
  {
    std::set<int> changed;
    for (Index n : snodes)
      for (Index h : t.node_hexes[n])
        for (int f = 0; f < 6; ++f) {
          Index g = t.hex_faces[h][f];
          if (t.face_valence[g] == 1 && is_surface_label(mesh_labels_of(h, f)))
            changed.insert(mesh_labels_of(h, f));
        }
    for (const LocalFace* f : new_boundary) changed.erase(lab[f->hex][f->local]);
    if (!changed.empty())
      for (Index g : t.boundary_faces) {
        if (changed.empty()) break;
        if (!unchanged_boundary_face(g)) continue;
        HexFace q = t.face_hexes[g][0];
        changed.erase(lab[q.hex][q.local]);
      }
    if (!changed.empty())
      return refuse(ExtractRefusal::SurfaceLost, "collapsing " + name +
                                                     " would remove every face of surface " +
                                                     std::to_string(*changed.begin()));
  }
  return {};
}

}  // namespace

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
    if ((!a_in_b && !b_in_a) || (A == B && A.size() >= 3))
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

  // Is the result a valid hex mesh? Checked around the sheet (cost of the sheet's
  // neighbourhood), or on the whole result when asked (the reference the properties use).
  if (opt.verify_globally) {
    ExtractResult bad = global_checks(mesh, labels, t, S, out, out_labels, name);
    if (!bad.ok()) return bad;
  } else {
    ExtractResult bad = local_checks(mesh, t, S, s, rep, removed, labels, lab, name);
    if (!bad.ok()) return bad;
  }
  mesh = std::move(out);
  labels = std::move(out_labels);
  return r;
}

}  // namespace funsheet
