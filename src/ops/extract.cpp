#include "ops/extract.hpp"

#include <algorithm>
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

std::vector<std::vector<int>> node_entities(const HexMesh& m, const FaceLabels& L) {
  Topology t = build_topology(m);
  std::vector<std::vector<int>> out(m.nodes.size());
  for (Index n = 0; n < m.num_nodes(); ++n)
    if (t.is_boundary_node[n]) out[n] = node_entity(m, t, L, n);
  return out;
}

ExtractResult extract_sheet(HexMesh& mesh, FaceLabels& labels, Index s, const ExtractOptions& opt) {
  if (labels.size() != mesh.hexes.size())
    throw Error("extract: the labels do not match the mesh (" + std::to_string(labels.size()) +
                " label rows for " + std::to_string(mesh.hexes.size()) + " hexes)");
  const Topology t = build_topology(mesh);
  const Sheets S = primal_sheets(mesh, t);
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

  // Is the result a valid hex mesh?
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
                        " (other sheets would merge)");
  }
  mesh = std::move(out);
  labels = std::move(out_labels);
  return r;
}

}  // namespace funsheet
