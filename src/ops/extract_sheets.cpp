#include "ops/extract_sheets.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "mesh/reference_hex.hpp"
#include "mesh/union_find.hpp"
#include "mesh/validity.hpp"
#include "ops/entity.hpp"

namespace funsheet {
namespace {

std::string entity_text(const std::vector<int>& s) {
  if (s.empty()) return "the volume";
  std::string out = s.size() == 1 ? "surface " : (s.size() == 2 ? "curve of surfaces " : "vertex of surfaces ");
  for (size_t i = 0; i < s.size(); ++i) out += (i ? "," : "") + std::to_string(s[i]);
  return out;
}

bool subset(const std::vector<int>& a, const std::vector<int>& b) {  // a ⊆ b, both sorted
  return std::includes(b.begin(), b.end(), a.begin(), a.end());
}

std::array<Index, 4> sorted4(std::array<Index, 4> k) {
  std::sort(k.begin(), k.end());
  return k;
}

bool distinct4(const std::array<Index, 4>& sorted) {
  return sorted[0] != sorted[1] && sorted[1] != sorted[2] && sorted[2] != sorted[3];
}

}  // namespace

Quotient contract_sheets(const HexMesh& mesh, const FaceLabels& labels, const Topology& t,
                         const Sheets& S, std::span<const Index> set, const ContractOptions& opt) {
  if (labels.size() != mesh.hexes.size())
    throw Error("extract: the labels do not match the mesh (" + std::to_string(labels.size()) +
                " label rows for " + std::to_string(mesh.hexes.size()) + " hexes)");
  Quotient q;
  const Index nn = mesh.num_nodes(), nh = mesh.num_hexes();
  q.in_set.assign(S.count(), 0);
  for (Index s : set) {
    if (s < 0 || s >= S.count())
      throw Error("extract: sheet " + std::to_string(s) + " does not exist (the mesh has " +
                  std::to_string(S.count()) + " sheets)");
    q.in_set[s] = 1;
  }
  // Node classes: components of the set's edges; class ids in order of smallest member.
  UnionFind uf(static_cast<size_t>(nn));
  for (Index s = 0; s < S.count(); ++s)
    if (q.in_set[s])
      for (Index e : S.sheet_edges[s]) uf.join(t.edges[e][0], t.edges[e][1]);
  q.class_of.assign(nn, kNone);
  std::vector<Index> class_of_root(nn, kNone), class_size;
  for (Index n = 0; n < nn; ++n) {
    Index r = uf.find(n);
    if (class_of_root[r] == kNone) {
      class_of_root[r] = q.classes++;
      class_size.push_back(0);
    }
    q.class_of[n] = class_of_root[r];
    ++class_size[q.class_of[n]];
  }
  // Members of the classes with more than one node (the others keep their node as it is).
  std::vector<std::vector<Index>> members(q.classes);
  for (Index n = 0; n < nn; ++n)
    if (class_size[q.class_of[n]] > 1) members[q.class_of[n]].push_back(n);

  // Each class's entity and position (docs/operations.md: the lowest-dimensional entity wins).
  std::vector<Vec3> pos(q.classes);
  for (Index n = 0; n < nn; ++n)
    if (class_size[q.class_of[n]] == 1) pos[q.class_of[n]] = mesh.nodes[n];
  for (Index c = 0; c < q.classes; ++c) {
    if (members[c].empty()) continue;
    std::vector<std::vector<int>> E;
    E.reserve(members[c].size());
    size_t top = 0;
    for (size_t i = 0; i < members[c].size(); ++i) {
      E.push_back(node_entity(mesh, t, labels, members[c][i]));
      if (E[i].size() > E[top].size()) top = i;
    }
    const Index vertex_nodes = static_cast<Index>(
        std::count_if(E.begin(), E.end(), [](const std::vector<int>& e) { return e.size() >= 3; }));
    std::string why;
    std::vector<Index> at;
    if (vertex_nodes > 1) {
      std::vector<size_t> v;
      for (size_t i = 0; i < E.size() && v.size() < 2; ++i)
        if (E[i].size() >= 3) v.push_back(i);
      at = {members[c][v[0]], members[c][v[1]]};
      why = "would merge node " + std::to_string(at[0]) + " (on " + entity_text(E[v[0]]) + ") with node " +
            std::to_string(at[1]) + " (on " + entity_text(E[v[1]]) + "): two model vertices";
    } else {
      for (size_t i = 0; i < E.size() && why.empty(); ++i)
        if (!subset(E[i], E[top])) {
          at = {members[c][top], members[c][i]};
          why = "would merge node " + std::to_string(at[0]) + " (on " + entity_text(E[top]) + ") with node " +
                std::to_string(at[1]) + " (on " + entity_text(E[i]) + "): entities that are not incident";
        }
    }
    if (!why.empty()) q.defects.push_back({ExtractRefusal::IncompatibleEntities, "the contraction " + why, {c}, {}});
    Vec3 mean{0, 0, 0};
    int k = 0;
    for (size_t i = 0; i < E.size(); ++i)
      if (E[i] == E[top]) {
        mean += mesh.nodes[members[c][i]];
        ++k;
      }
    mean = mean / static_cast<double>(k);
    pos[c] = opt.place ? opt.place(E[top], mean) : mean;
  }

  // Removed hexes; a hex collapsed along one direction whose two faces across it are both on
  // the boundary would flatten a one-hex-thick part (extract_sheet's collapses_thin_part).
  q.removed.assign(nh, 0);
  for (Index h = 0; h < nh; ++h) {
    int groups = 0, g0 = -1;
    for (int g = 0; g < 3; ++g)
      if (q.in_set[S.hex_sheet[h][g]]) {
        ++groups;
        g0 = g;
      }
    if (groups == 0) continue;
    q.removed[h] = 1;
    ++q.removed_hexes;
    if (groups == 1 && t.face_valence[t.hex_faces[h][2 * g0]] == 1 &&
        t.face_valence[t.hex_faces[h][2 * g0 + 1]] == 1)
      q.defects.push_back({ExtractRefusal::CollapsesThinPart,
                           "hex " + std::to_string(h) + " of sheet " + std::to_string(S.hex_sheet[h][g0]) +
                               " has both faces across the sheet on the boundary: the contraction would "
                               "flatten a one-hex-thick part of the mesh",
                           {},
                           {h}});
  }

  // Labels of the faces that become one face (grouped by their 4 classes).
  std::vector<int> face_label_after(t.num_faces(), kNoLabel);
  {
    std::vector<std::pair<std::array<Index, 4>, Index>> keys;
    keys.reserve(t.num_faces());
    for (Index f = 0; f < t.num_faces(); ++f) {
      std::array<Index, 4> k;
      for (int i = 0; i < 4; ++i) k[i] = q.class_of[t.faces[f][i]];
      k = sorted4(k);
      if (distinct4(k)) keys.push_back({k, f});
    }
    std::sort(keys.begin(), keys.end());
    for (size_t i = 0; i < keys.size();) {
      size_t j = i;
      while (j < keys.size() && keys[j].first == keys[i].first) ++j;
      int boundary = kNoLabel, any = kNoLabel;
      for (size_t k = i; k < j; ++k) {
        const Index f = keys[k].second;
        const HexFace& hf = t.face_hexes[f][0];
        const int l = labels[hf.hex][hf.local];
        if (boundary == kNoLabel && t.face_valence[f] == 1 && l != kNoLabel) boundary = l;
        if (any == kNoLabel && l != kNoLabel) any = l;
      }
      const int l = boundary != kNoLabel ? boundary : any;
      for (size_t k = i; k < j; ++k) face_label_after[keys[k].second] = l;
      i = j;
    }
  }

  // The surviving hexes on the classes they use (node ids in class order).
  q.class_node.assign(q.classes, kNone);
  for (Index h = 0; h < nh; ++h)
    if (!q.removed[h])
      for (Index n : mesh.hexes[h]) q.class_node[q.class_of[n]] = 0;
  for (Index c = 0; c < q.classes; ++c)
    if (q.class_node[c] != kNone) q.class_node[c] = q.mesh.add_node(pos[c]);
  q.node_map.assign(nn, kNone);
  for (Index n = 0; n < nn; ++n) q.node_map[n] = q.class_node[q.class_of[n]];
  q.hex_map.assign(nh, kNone);
  for (Index h = 0; h < nh; ++h) {
    if (q.removed[h]) continue;
    Hex x = mesh.hexes[h];
    for (Index& n : x) n = q.node_map[n];
    q.hex_map[h] = q.mesh.add_hex(x);
    std::array<int, 6> l;
    for (int k = 0; k < 6; ++k) {
      const int after = face_label_after[t.hex_faces[h][k]];
      l[k] = after;  // kNoLabel when the face degenerates (the hex is then refused)
    }
    q.labels.push_back(l);
  }
  return q;
}

std::vector<QuotientDefect> quotient_defects(const HexMesh& mesh, const FaceLabels& labels, const Topology& t,
                                             const Sheets& S, const Quotient& q, size_t cap) {
  std::vector<QuotientDefect> out = q.defects;
  const HexMesh& m = q.mesh;
  if (m.hexes.empty()) {
    out.push_back({ExtractRefusal::EmptyResult, "the contraction leaves no hex", {}, {}});
    return out;
  }
  std::vector<Index> node_class(m.num_nodes(), kNone);
  for (Index c = 0; c < q.classes; ++c)
    if (q.class_node[c] != kNone) node_class[q.class_node[c]] = c;
  std::vector<Index> class_root(q.classes, kNone);  // smallest input node of each class
  for (Index n = mesh.num_nodes() - 1; n >= 0; --n) class_root[q.class_of[n]] = n;
  std::vector<Index> input_hex(m.num_hexes(), kNone);
  for (Index h = 0; h < mesh.num_hexes(); ++h)
    if (q.hex_map[h] != kNone) input_hex[q.hex_map[h]] = h;
  auto node_name = [&](Index v) { return std::to_string(class_root[node_class[v]]); };
  auto classes_of = [&](std::initializer_list<Index> nodes) {
    std::vector<Index> c;
    for (Index v : nodes) c.push_back(node_class[v]);
    return c;
  };

  // Two boundary faces of surviving hexes glued into one face.
  {
    std::vector<std::pair<std::array<Index, 4>, Index>> faces;  // (classes, input hex)
    for (Index h = 0; h < mesh.num_hexes(); ++h) {
      if (q.removed[h]) continue;
      for (int f = 0; f < 6; ++f) {
        if (t.face_valence[t.hex_faces[h][f]] != 1) continue;
        std::array<Index, 4> k;
        for (int i = 0; i < 4; ++i) k[i] = q.class_of[mesh.hexes[h][ref::kFaces[f][i]]];
        faces.push_back({sorted4(k), h});
      }
    }
    std::sort(faces.begin(), faces.end());
    size_t found = 0;
    for (size_t i = 1; i < faces.size() && found < cap; ++i)
      if (faces[i].first == faces[i - 1].first && distinct4(faces[i].first)) {
        ++found;
        const auto& k = faces[i].first;
        out.push_back({ExtractRefusal::GluesBoundary,
                       "the contraction would glue boundary faces of hexes " + std::to_string(faces[i - 1].second) +
                           " and " + std::to_string(faces[i].second) + " together",
                       {k[0], k[1], k[2], k[3]},
                       {faces[i - 1].second, faces[i].second}});
      }
  }

  // Validity of the result (paper Defs. 1-2).
  const Topology t2 = build_topology(m);
  bool invalid = false;
  {
    auto rank = [](Problem p) { return p == Problem::RepeatedNode ? 0 : (p == Problem::DuplicateHex ? 1 : 2); };
    std::vector<Diagnostic> diags = validate(m, t2, cap);
    std::stable_sort(diags.begin(), diags.end(),
                     [&](const Diagnostic& a, const Diagnostic& b) { return rank(a.problem) < rank(b.problem); });
    for (const Diagnostic& d : diags) {
      if (!is_combinatorial(d.problem)) continue;
      invalid = true;
      QuotientDefect x;
      x.message = "the quotient would be invalid: " + d.message;
      switch (d.problem) {
        case Problem::RepeatedNode:
          x.code = ExtractRefusal::DegenerateHex;
          x.hexes = {input_hex[d.entity]};
          for (Index v : m.hexes[d.entity]) x.classes.push_back(node_class[v]);
          break;
        case Problem::DuplicateHex:
          x.code = ExtractRefusal::DuplicateHex;
          x.hexes = {input_hex[d.entity], input_hex[d.other]};
          for (Index v : m.hexes[d.entity]) x.classes.push_back(node_class[v]);
          break;
        case Problem::FaceInThreeHexes:
          x.code = ExtractRefusal::InvalidResult;
          for (Index v : t2.faces[d.entity]) x.classes.push_back(node_class[v]);
          break;
        case Problem::InconsistentOrientation:
          x.code = ExtractRefusal::InvalidResult;
          x.hexes = {input_hex[d.entity], input_hex[d.other]};
          break;
        case Problem::NonManifoldBoundaryEdge:
          x.code = ExtractRefusal::InvalidResult;
          x.classes = classes_of({t2.edges[d.entity][0], t2.edges[d.entity][1]});
          break;
        case Problem::PinchedBoundaryVertex:
          x.code = ExtractRefusal::InvalidResult;
          x.classes = classes_of({d.entity});
          break;
        default: break;
      }
      out.push_back(std::move(x));
    }
  }
  if (invalid) return out;  // the dual of an invalid mesh says nothing more

  // Interior edges in fewer than 3 hexes (unless the input had them: a doublet of the input).
  {
    size_t found = 0;
    for (Index e = 0; e < t2.num_edges() && found < cap; ++e)
      if (!t2.is_boundary_edge[e] && t2.edge_hexes[e].size() < 3 && !input_had_low_valence_edge(t, t2, input_hex, e)) {
        ++found;
        out.push_back({ExtractRefusal::LowValenceEdge,
                       "the quotient would have interior edge (nodes " + node_name(t2.edges[e][0]) + ", " +
                           node_name(t2.edges[e][1]) + ") in " + std::to_string(t2.edge_hexes[e].size()) + " hexes",
                       classes_of({t2.edges[e][0], t2.edges[e][1]}),
                       {}});
      }
  }

  // Each sheet of the result comes from one input sheet outside the set, and each of those
  // survives as one sheet.
  {
    const Sheets S2 = primal_sheets(m, t2);
    std::vector<Index> from(S2.count(), kNone), first_hex(S2.count(), kNone);
    std::vector<Index> image(S.count(), kNone);
    std::set<std::pair<Index, Index>> reported;
    size_t merges = 0, splits = 0;
    for (Index h = 0; h < mesh.num_hexes(); ++h) {
      const Index nhx = q.hex_map[h];
      if (nhx == kNone) continue;
      for (int g = 0; g < 3; ++g) {
        const Index o = S.hex_sheet[h][g], n = S2.hex_sheet[nhx][g];
        if (from[n] == kNone) {
          from[n] = o;
          first_hex[n] = h;
        } else if (from[n] != o && merges < cap && reported.insert({std::min(o, from[n]), std::max(o, from[n])}).second) {
          ++merges;
          out.push_back({ExtractRefusal::MergesSheets,
                         "the contraction would merge sheets " + std::to_string(from[n]) + " and " + std::to_string(o),
                         {},
                         {first_hex[n], h}});
        }
        if (image[o] == kNone) {
          image[o] = n;
        } else if (image[o] != n && splits < cap && reported.insert({o, kNone}).second) {
          ++splits;
          out.push_back({ExtractRefusal::MergesSheets,
                         "the contraction would split sheet " + std::to_string(o) + " in two",
                         {},
                         {h}});
        }
      }
    }
    size_t gone = 0;
    for (Index o = 0; o < S.count() && gone < cap; ++o)
      if (!q.in_set[o] && image[o] == kNone) {
        ++gone;
        QuotientDefect x{ExtractRefusal::RemovesOtherSheet,
                         "the contraction would remove sheet " + std::to_string(o) +
                             " too (all its hexes lie in sheets of the set)",
                         {},
                         {}};
        for (Index h : S.sheet_hexes[o]) x.hexes.push_back(h);
        out.push_back(std::move(x));
      }
  }

  // Surface labels that lose every boundary face.
  {
    std::map<int, std::vector<Index>> before;  // label -> input hexes with a boundary face on it
    for (Index f : t.boundary_faces) {
      const HexFace& hf = t.face_hexes[f][0];
      const int l = labels[hf.hex][hf.local];
      if (is_surface_label(l)) before[l].push_back(hf.hex);
    }
    std::set<int> after;
    for (Index f : t2.boundary_faces) {
      const HexFace& hf = t2.face_hexes[f][0];
      if (is_surface_label(q.labels[hf.hex][hf.local])) after.insert(q.labels[hf.hex][hf.local]);
    }
    for (auto& [l, hexes] : before)
      if (!after.count(l))
        out.push_back({ExtractRefusal::SurfaceLost,
                       "the contraction would remove every face of surface " + std::to_string(l),
                       {},
                       hexes});
  }
  return out;
}

ExtractSetResult extract_sheets(HexMesh& mesh, FaceLabels& labels, const Topology& t, const Sheets& S,
                                std::span<const Index> set, const ExtractSetOptions& opt) {
  ExtractSetResult r;
  auto refuse = [&](ExtractRefusal why, const std::string& msg) {
    r.refusal = why;
    r.message = "extraction refused (" + std::string(to_string(why)) + "): " + msg;
    return r;
  };
  for (Index s : set) {
    if (s < 0 || s >= S.count())
      return refuse(ExtractRefusal::NoSuchSheet, "sheet " + std::to_string(s) + " does not exist (the mesh has " +
                                                     std::to_string(S.count()) + " sheets)");
    if (std::find(opt.protected_sheets.begin(), opt.protected_sheets.end(), s) != opt.protected_sheets.end() ||
        (opt.is_protected && opt.is_protected(s)))
      return refuse(ExtractRefusal::Protected, "sheet " + std::to_string(s) + " is protected");
  }
  r.quotient = contract_sheets(mesh, labels, t, S, set, opt.contract);
  r.defects = quotient_defects(mesh, labels, t, S, r.quotient, opt.max_defects_per_kind);
  if (!r.defects.empty()) return refuse(r.defects.front().code, r.defects.front().message);
  mesh = std::move(r.quotient.mesh);
  labels = std::move(r.quotient.labels);
  return r;
}

ExtractSetResult extract_sheets(HexMesh& mesh, FaceLabels& labels, std::span<const Index> set,
                                const ExtractSetOptions& opt) {
  const Topology t = build_topology(mesh);
  const Sheets S = primal_sheets(mesh, t);
  return extract_sheets(mesh, labels, t, S, set, opt);
}

}  // namespace funsheet
