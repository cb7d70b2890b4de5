#include "ops/extract_sheets.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "mesh/reference_hex.hpp"
#include "mesh/union_find.hpp"
#include "mesh/validity.hpp"
#include "ops/entity.hpp"
#include "ops/extract_rules.hpp"

namespace funsheet {
namespace {

namespace rules = extract_rules;

std::array<Index, 4> sorted4(std::array<Index, 4> k) {
  std::sort(k.begin(), k.end());
  return k;
}

bool distinct4(const std::array<Index, 4>& sorted) {
  return sorted[0] != sorted[1] && sorted[1] != sorted[2] && sorted[2] != sorted[3];
}

/// Node classes: the components of the set's edges; class ids in order of smallest member.
/// Returns each class's size.
std::vector<Index> node_classes(const HexMesh& mesh, const Topology& t, const Sheets& S, Quotient& q) {
  const Index nn = mesh.num_nodes();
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
  return class_size;
}

/// Why the nodes of one class (entities E) may not merge, naming two of them; empty if they
/// may: two model vertices, or an entity not in the closure of the class's entity E[top].
std::string incompatible_class(const std::vector<Index>& members, const std::vector<std::vector<int>>& E, size_t top) {
  auto pair_text = [&](size_t i, size_t j) {
    return "would merge node " + std::to_string(members[i]) + " (on " + rules::entity_text(E[i]) + ") with node " +
           std::to_string(members[j]) + " (on " + rules::entity_text(E[j]) + ")";
  };
  std::vector<size_t> v;
  for (size_t i = 0; i < E.size() && v.size() < 2; ++i)
    if (rules::is_vertex(E[i])) v.push_back(i);
  if (v.size() > 1) return pair_text(v[0], v[1]) + ": two model vertices";
  for (size_t i = 0; i < E.size(); ++i)
    if (!rules::subset(E[i], E[top])) return pair_text(top, i) + ": entities that are not incident";
  return {};
}

/// Each class's entity and position (docs/operations.md: the lowest-dimensional entity wins;
/// the mean of its nodes on it, moved by opt.place); IncompatibleEntities where its nodes lie
/// on entities that are not incident.
std::vector<Vec3> class_positions(const HexMesh& mesh, const FaceLabels& labels, const Topology& t,
                                  const std::vector<Index>& class_size, const ContractOptions& opt, Quotient& q) {
  const Index nn = mesh.num_nodes();
  std::vector<std::vector<Index>> members(q.classes);  // of the classes with more than one node
  std::vector<Vec3> pos(q.classes);
  for (Index n = 0; n < nn; ++n) {
    if (class_size[q.class_of[n]] > 1)
      members[q.class_of[n]].push_back(n);
    else
      pos[q.class_of[n]] = mesh.nodes[n];
  }
  for (Index c = 0; c < q.classes; ++c) {
    if (members[c].empty()) continue;
    std::vector<std::vector<int>> E;
    E.reserve(members[c].size());
    size_t top = 0;
    for (size_t i = 0; i < members[c].size(); ++i) {
      E.push_back(node_entity(mesh, t, labels, members[c][i]));
      if (E[i].size() > E[top].size()) top = i;
    }
    if (std::string why = incompatible_class(members[c], E, top); !why.empty())
      q.defects.push_back({ExtractRefusal::IncompatibleEntities, "the contraction " + why, {c}, {}});
    std::vector<Vec3> on_top;
    for (size_t i = 0; i < E.size(); ++i)
      if (E[i] == E[top]) on_top.push_back(mesh.nodes[members[c][i]]);
    if (std::optional<Vec3> p = opt.place_run ? opt.place_run(E[top], on_top) : std::nullopt) {
      pos[c] = *p;
      continue;
    }
    Vec3 mean{0, 0, 0};
    for (const Vec3& p : on_top) mean += p;
    mean = mean / static_cast<double>(on_top.size());
    pos[c] = opt.place ? opt.place(E[top], mean) : mean;
  }
  return pos;
}

/// The hexes of the set's sheets; CollapsesThinPart for one collapsed along one direction
/// whose two faces across it are both on the boundary.
void remove_set_hexes(const HexMesh& mesh, const Topology& t, const Sheets& S, Quotient& q) {
  const Index nh = mesh.num_hexes();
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
    if (groups == 1 && t.face_valence[t.hex_faces[h][2 * g0]] == 1 && t.face_valence[t.hex_faces[h][2 * g0 + 1]] == 1)
      q.defects.push_back({ExtractRefusal::CollapsesThinPart,
                           rules::thin_part_message(h, "sheet " + std::to_string(S.hex_sheet[h][g0]), "contraction"),
                           {},
                           {h}});
  }
}

/// Per input face, the label of the face it becomes: faces on the same 4 classes become one
/// and carry the boundary face's label if one has one, else the first label (face id order).
std::vector<int> labels_after(const FaceLabels& labels, const Topology& t, const Quotient& q) {
  std::vector<int> after(t.num_faces(), kNoLabel);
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
    for (size_t k = i; k < j; ++k) after[keys[k].second] = l;
    i = j;
  }
  return after;
}

/// The surviving hexes on the classes they use (node ids in class order), with the labels
/// their faces carry on (kNoLabel on a face that degenerates: the hex is then refused).
void build_quotient_mesh(const HexMesh& mesh, const Topology& t, const std::vector<Vec3>& pos,
                         const std::vector<int>& face_label_after, Quotient& q) {
  const Index nn = mesh.num_nodes(), nh = mesh.num_hexes();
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
    for (int k = 0; k < 6; ++k) l[k] = face_label_after[t.hex_faces[h][k]];
    q.labels.push_back(l);
  }
}

}  // namespace

Quotient contract_sheets(const HexMesh& mesh, const FaceLabels& labels, const Topology& t,
                         const Sheets& S, std::span<const Index> set, const ContractOptions& opt) {
  require_labels_match(mesh, labels, "extract");
  Quotient q;
  q.in_set.assign(S.count(), 0);
  for (Index s : set) {
    if (s < 0 || s >= S.count())
      throw Error("extract: sheet " + std::to_string(s) + " does not exist (the mesh has " +
                  std::to_string(S.count()) + " sheets)");
    q.in_set[s] = 1;
  }
  const std::vector<Index> class_size = node_classes(mesh, t, S, q);
  const std::vector<Vec3> pos = class_positions(mesh, labels, t, class_size, opt, q);
  remove_set_hexes(mesh, t, S, q);
  build_quotient_mesh(mesh, t, pos, labels_after(labels, t, q), q);
  return q;
}

namespace {

/// Where quotient_defects' rules look: the quotient's nodes as classes, its hexes as input
/// hexes.
struct QuotientView {
  const Quotient& q;
  std::vector<Index> node_class;  // node of q.mesh -> class
  std::vector<Index> class_root;  // smallest input node of each class
  std::vector<Index> input_hex;   // hex of q.mesh -> input hex

  QuotientView(const HexMesh& mesh, const Quotient& quotient) : q(quotient) {
    node_class.assign(q.mesh.num_nodes(), kNone);
    for (Index c = 0; c < q.classes; ++c)
      if (q.class_node[c] != kNone) node_class[q.class_node[c]] = c;
    class_root.assign(q.classes, kNone);
    for (Index n = mesh.num_nodes() - 1; n >= 0; --n) class_root[q.class_of[n]] = n;
    input_hex = rules::inverse_hex_map(q.hex_map, q.mesh.num_hexes());
  }
  std::string node_name(Index v) const { return std::to_string(class_root[node_class[v]]); }
  std::vector<Index> classes_of(std::initializer_list<Index> nodes) const {
    std::vector<Index> c;
    for (Index v : nodes) c.push_back(node_class[v]);
    return c;
  }
};

/// Two boundary faces of surviving hexes glued into one face.
void glued_boundary_defects(const HexMesh& mesh, const Topology& t, const Quotient& q, size_t cap,
                            std::vector<QuotientDefect>& out) {
  rules::KeyedFaces faces;  // (classes, input hex)
  for (Index h = 0; h < mesh.num_hexes(); ++h) {
    if (q.removed[h]) continue;
    for (int f = 0; f < 6; ++f) {
      if (t.face_valence[t.hex_faces[h][f]] != 1) continue;
      std::array<Index, 4> k;
      for (int i = 0; i < 4; ++i) k[i] = q.class_of[mesh.hexes[h][ref::kFaces[f][i]]];
      if (distinct4(k = sorted4(k))) faces.push_back({k, h});
    }
  }
  for (size_t i : rules::glued_boundary_faces(faces, cap)) {
    const auto& k = faces[i].first;
    out.push_back({ExtractRefusal::GluesBoundary,
                   "the contraction would glue boundary faces of hexes " + std::to_string(faces[i - 1].second) +
                       " and " + std::to_string(faces[i].second) + " together",
                   {k[0], k[1], k[2], k[3]},
                   {faces[i - 1].second, faces[i].second}});
  }
}

/// The combinatorial problems of the quotient as a hex mesh (paper Defs. 1-2), each with where
/// it is; whether there was one.
bool invalid_defects(const QuotientView& v, const Topology& t2, size_t cap, std::vector<QuotientDefect>& out) {
  const HexMesh& m = v.q.mesh;
  const std::vector<Diagnostic> diags = rules::combinatorial_problems(m, t2, cap);
  for (const Diagnostic& d : diags) {
    QuotientDefect x;
    x.code = rules::refusal_for(d.problem);
    x.message = "the quotient would be invalid: " + d.message;
    switch (d.problem) {
      case Problem::RepeatedNode:
        x.hexes = {v.input_hex[d.entity]};
        for (Index n : m.hexes[d.entity]) x.classes.push_back(v.node_class[n]);
        break;
      case Problem::DuplicateHex:
        x.hexes = {v.input_hex[d.entity], v.input_hex[d.other]};
        for (Index n : m.hexes[d.entity]) x.classes.push_back(v.node_class[n]);
        break;
      case Problem::FaceInThreeHexes:
        for (Index n : t2.faces[d.entity]) x.classes.push_back(v.node_class[n]);
        break;
      case Problem::InconsistentOrientation: x.hexes = {v.input_hex[d.entity], v.input_hex[d.other]}; break;
      case Problem::NonManifoldBoundaryEdge:
        x.classes = v.classes_of({t2.edges[d.entity][0], t2.edges[d.entity][1]});
        break;
      case Problem::PinchedBoundaryVertex: x.classes = v.classes_of({d.entity}); break;
      default: break;
    }
    out.push_back(std::move(x));
  }
  return !diags.empty();
}

/// Each sheet of the result comes from one input sheet outside the set, and each of those
/// survives as one sheet.
void sheet_defects(const Sheets& S, const Sheets& S2, const Quotient& q, size_t cap, std::vector<QuotientDefect>& out) {
  const rules::SheetFates fates = rules::sheet_fates(S, S2, q.hex_map, q.in_set, cap);
  for (const auto& x : fates.changes)
    if (x.split)
      out.push_back({ExtractRefusal::MergesSheets, "the contraction would split sheet " + std::to_string(x.sheet) + " in two",
                     {},
                     {x.hex}});
    else
      out.push_back({ExtractRefusal::MergesSheets,
                     "the contraction would merge sheets " + std::to_string(x.earlier) + " and " + std::to_string(x.sheet),
                     {},
                     {x.first_hex, x.hex}});
  for (Index o : fates.vanished) {
    QuotientDefect x{ExtractRefusal::RemovesOtherSheet,
                     "the contraction would remove sheet " + std::to_string(o) + " too (all its hexes lie in sheets of the set)",
                     {},
                     {}};
    for (Index h : S.sheet_hexes[o]) x.hexes.push_back(h);
    out.push_back(std::move(x));
  }
}

}  // namespace

std::vector<QuotientDefect> quotient_defects(const HexMesh& mesh, const FaceLabels& labels, const Topology& t,
                                             const Sheets& S, const Quotient& q, size_t cap) {
  std::vector<QuotientDefect> out = q.defects;
  if (q.mesh.hexes.empty()) {
    out.push_back({ExtractRefusal::EmptyResult, "the contraction leaves no hex", {}, {}});
    return out;
  }
  glued_boundary_defects(mesh, t, q, cap, out);
  const QuotientView v(mesh, q);
  const Topology t2 = build_topology(q.mesh);
  if (invalid_defects(v, t2, cap, out)) return out;  // the dual of an invalid mesh says nothing more
  for (Index e : rules::new_low_valence_edges(t, t2, v.input_hex, cap))
    out.push_back({ExtractRefusal::LowValenceEdge,
                   "the quotient would have interior edge (nodes " + v.node_name(t2.edges[e][0]) + ", " +
                       v.node_name(t2.edges[e][1]) + ") in " + std::to_string(t2.edge_hexes[e].size()) + " hexes",
                   v.classes_of({t2.edges[e][0], t2.edges[e][1]}),
                   {}});
  sheet_defects(S, primal_sheets(q.mesh, t2), q, cap, out);
  for (auto& [l, hexes] : rules::lost_surfaces(t, labels, t2, q.labels))
    out.push_back({ExtractRefusal::SurfaceLost, "the contraction would remove every face of surface " + std::to_string(l),
                   {},
                   hexes});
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
