#include "dual/sheets.hpp"

#include <algorithm>
#include <numeric>

#include "mesh/huge_pages.hpp"
#include "mesh/reference_hex.hpp"
#include "mesh/union_find.hpp"

namespace funsheet {

namespace {

/// A union-find over n items (edges or faces), its array in huge pages (mesh/huge_pages.hpp).
UnionFind huge_union_find(Index n) {
  UnionFind uf(0);
  reserve_huge(uf.p, n);
  uf.p.resize(n);
  std::iota(uf.p.begin(), uf.p.end(), 0);
  return uf;
}

/// Per hex and direction g = 0, 1, 2: the class of item(h, g) (kNone where it is kNone).
template <class Item>
std::vector<std::array<Index, 3>> hex_classes(Index nh, const std::vector<Index>& item_class, Item item) {
  std::vector<std::array<Index, 3>> out;
  reserve_huge(out, nh);
  out.resize(nh);
  for (Index h = 0; h < nh; ++h)
    for (int g = 0; g < 3; ++g) {
      const Index i = item(h, g);
      out[h][g] = i == kNone ? kNone : item_class[i];
    }
  return out;
}

/// Relabel union-find classes to 0..k-1 in order of their smallest member, in place: the
/// parent array becomes the class array. A parent is never larger than its child (the root
/// is the smallest member and path halving only moves to ancestors), so when i is reached
/// every j < i already holds its class id, and i's class is its parent's.
std::vector<Index> compact_classes(UnionFind& uf, Index& classes) {
  std::vector<Index> c = std::move(uf.p);
  classes = 0;
  for (Index i = 0; i < static_cast<Index>(c.size()); ++i) c[i] = c[i] == i ? classes++ : c[c[i]];
  return c;
}

/// CSR of (class -> hexes), each hex once per class, ascending.
Csr group_hexes(const std::vector<std::array<Index, 3>>& hex_class, Index classes) {
  Csr c;
  c.offsets.assign(classes + 1, 0);
  auto distinct = [](const std::array<Index, 3>& a, int g) {
    for (int k = 0; k < g; ++k)
      if (a[k] == a[g]) return false;
    return true;
  };
  for (const auto& a : hex_class)
    for (int g = 0; g < 3; ++g)
      if (distinct(a, g)) ++c.offsets[a[g] + 1];
  for (size_t i = 1; i < c.offsets.size(); ++i) c.offsets[i] += c.offsets[i - 1];
  reserve_huge(c.items, c.offsets.back());
  c.items.resize(c.offsets.back());
  std::vector<Index> fill(c.offsets.begin(), c.offsets.end() - 1);
  for (Index h = 0; h < static_cast<Index>(hex_class.size()); ++h)
    for (int g = 0; g < 3; ++g)
      if (distinct(hex_class[h], g)) c.items[fill[hex_class[h][g]]++] = h;
  return c;
}

}  // namespace

Sheets primal_sheets(const HexMesh& m, const Topology& t) {
  Sheets s;
  const Index ne = t.num_edges(), nh = m.num_hexes();
  UnionFind uf = huge_union_find(ne);
  for (Index h = 0; h < nh; ++h)
    for (int g = 0; g < 3; ++g)
      for (int k = 1; k < 4; ++k) {
        Index a = t.hex_edges[h][4 * g], b = t.hex_edges[h][4 * g + k];
        if (a != kNone && b != kNone) uf.join(a, b);
      }
  Index count = 0;
  s.edge_sheet = compact_classes(uf, count);
  s.hex_sheet = hex_classes(nh, s.edge_sheet, [&](Index h, int g) { return t.hex_edges[h][4 * g]; });
  s.sheet_hexes = group_hexes(s.hex_sheet, count);

  // Edges per sheet.
  s.sheet_edges.offsets.assign(count + 1, 0);
  for (Index e = 0; e < ne; ++e) ++s.sheet_edges.offsets[s.edge_sheet[e] + 1];
  for (Index i = 1; i <= count; ++i) s.sheet_edges.offsets[i] += s.sheet_edges.offsets[i - 1];
  s.sheet_edges.items.resize(ne);
  {
    std::vector<Index> fill(s.sheet_edges.offsets.begin(), s.sheet_edges.offsets.end() - 1);
    for (Index e = 0; e < ne; ++e) s.sheet_edges.items[fill[s.edge_sheet[e]]++] = e;
  }

  s.self_intersecting.assign(count, 0);
  for (Index h = 0; h < nh; ++h) {
    const auto& a = s.hex_sheet[h];
    if (a[0] == a[1] || a[0] == a[2]) s.self_intersecting[a[0]] = 1;
    if (a[1] == a[2]) s.self_intersecting[a[1]] = 1;
  }

  // Self-touching: a node that is an end of >= 2 edges of one sheet. Edges are sorted by
  // node pair, so the edges whose first (smaller) node is n are a run of `edges`; those whose
  // second node is n are gathered per node (their sheets, by counting). A sheet seen twice
  // at one node (stamped with the node) touches itself there (or intersects).
  s.self_touching.assign(count, 0);
  {
    const Index nn = m.num_nodes();
    Csr second;  // per node, the sheets of the edges whose second node it is
    second.offsets.assign(nn + 1, 0);
    for (Index e = 0; e < ne; ++e) ++second.offsets[t.edges[e][1] + 1];
    for (Index n = 0; n < nn; ++n) second.offsets[n + 1] += second.offsets[n];
    second.items.resize(ne);
    {
      std::vector<Index> fill(second.offsets.begin(), second.offsets.end() - 1);
      for (Index e = 0; e < ne; ++e) second.items[fill[t.edges[e][1]]++] = s.edge_sheet[e];
    }
    std::vector<Index> seen_at(count, kNone);
    auto see = [&](Index P, Index n) {
      if (seen_at[P] == n) {
        if (!s.self_intersecting[P]) s.self_touching[P] = 1;
      } else {
        seen_at[P] = n;
      }
    };
    Index e = 0;
    for (Index n = 0; n < nn; ++n) {
      for (; e < ne && t.edges[e][0] == n; ++e) see(s.edge_sheet[e], n);
      for (Index P : second[n]) see(P, n);
    }
  }

  s.closed.assign(count, 1);
  for (Index e = 0; e < ne; ++e)
    if (t.is_boundary_edge[e]) s.closed[s.edge_sheet[e]] = 0;
  return s;
}

Chords primal_chords(const HexMesh& m, const Topology& t, const Sheets& s) {
  Chords c;
  const Index nf = t.num_faces(), nh = m.num_hexes();
  UnionFind uf = huge_union_find(nf);
  for (Index h = 0; h < nh; ++h)
    for (int a = 0; a < 3; ++a) {
      Index f0 = t.hex_faces[h][2 * a], f1 = t.hex_faces[h][2 * a + 1];
      if (f0 != kNone && f1 != kNone) uf.join(f0, f1);
    }
  Index count = 0;
  c.face_chord = compact_classes(uf, count);
  c.hex_chord = hex_classes(nh, c.face_chord, [&](Index h, int a) { return t.hex_faces[h][2 * a]; });
  c.chord_hexes = group_hexes(c.hex_chord, count);
  c.chord_sheets.assign(count, {kNone, kNone});
  for (Index h = 0; h < nh; ++h)
    for (int a = 0; a < 3; ++a) {
      Index k = c.hex_chord[h][a];
      if (k == kNone || c.chord_sheets[k][0] != kNone) continue;
      Index p = s.hex_sheet[h][(a + 1) % 3], q = s.hex_sheet[h][(a + 2) % 3];
      c.chord_sheets[k] = {std::min(p, q), std::max(p, q)};
    }
  return c;
}

}  // namespace funsheet
