// The vertex type tables: the paper's (Sect. 3.1) as data, and the derived one (vertex
// links, see types.hpp), computed by an exhaustive peeling search over triangulated discs.
#include "classify/types.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <mutex>
#include <utility>

#include "mesh/hex_mesh.hpp"

namespace funsheet::classify {

const std::vector<VertexType>& paper_vertex_types() {
  // Sect. 3.1, word for word: 3-valent types as multisets, 4-valent ones as opposite pairs.
  static const std::vector<VertexType> t = {
      {"V3A", {1, 1, 1}, 1}, {"V3B", {1, 1, 2}, 2}, {"V3C", {3, 3, 3}, 7},
      {"V3D", {3, 3, 2}, 0}, {"V4A", {1, 2, 1, 2}, 2}, {"V4B", {1, 3, 1, 3}, 0},
      {"V4C", {2, 3, 2, 3}, 0}, {"V4D", {2, 2, 2, 2}, 4}, {"V4E", {3, 3, 3, 3}, 0},
  };
  return t;
}

std::vector<std::vector<int>> cyclic_variants(const std::vector<int>& p) {
  std::vector<std::vector<int>> out;
  const std::size_t n = p.size();
  for (int dir = 0; dir < 2; ++dir)
    for (std::size_t r = 0; r < n; ++r) {
      std::vector<int> v(n);
      for (std::size_t k = 0; k < n; ++k) v[k] = dir == 0 ? p[(r + k) % n] : p[(r + n - k) % n];
      if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(std::move(v));
    }
  return out;
}

bool cyclic_match(const std::vector<int>& pattern, const std::vector<int>& types) {
  if (pattern.size() != types.size()) return false;
  for (const auto& v : cyclic_variants(pattern))
    if (v == types) return true;
  return false;
}

std::vector<int> canonical_cyclic(const std::vector<int>& types) {
  auto vs = cyclic_variants(types);
  return vs.empty() ? types : *std::min_element(vs.begin(), vs.end());
}

std::string pattern_string(const std::vector<int>& p) {
  std::string s = "(";
  for (std::size_t k = 0; k < p.size(); ++k) s += (k ? "," : "") + std::to_string(p[k]);
  return s + ")";
}

// ---------------------------------------------------------------------------------------
// Derivation from the vertex link.
//
// The search peels a triangulated disc: the current regions (simple cycles of link
// vertices, still to be triangulated) are kept on a stack; the first edge (u, w) of the top
// region gets its triangle (u, w, x), where x is either another vertex of that region
// (splitting it in two) or a new interior vertex (the region grows by one vertex). Every
// triangulated disc whose boundary is the given polygon is produced this way (the apex of
// the first edge's triangle is determined by the triangulation), so the search is exhaustive
// up to the triangle bound.
namespace {

constexpr int kMaxType = 3;
// Link vertices: n corners, at most 2n subdividing ones, fewer interior ones than triangles.
constexpr int kMaxLinkVertices = 64;
static_assert(3 * kMaxDerivedValence + 2 * kMaxDerivedValence + 4 <= kMaxLinkVertices);

// The link's edges as one bit row per vertex.
struct LinkEdges {
  std::uint64_t row[kMaxLinkVertices] = {};
  bool has(int a, int b) const { return (row[a] >> b) & 1u; }
  void insert(int a, int b) { row[a] |= std::uint64_t{1} << b, row[b] |= std::uint64_t{1} << a; }
  void erase(int a, int b) { row[a] &= ~(std::uint64_t{1} << b), row[b] &= ~(std::uint64_t{1} << a); }
};

struct LinkSearch {
  int n = 0;                      // corners 0..n-1
  int max_tri = 0;
  std::vector<int> kind;          // 0 corner, 1 subdividing, 2 interior
  std::vector<int> side_of;       // for boundary vertices: side of a boundary edge starting here
  std::vector<int> count;         // triangles per link vertex
  std::vector<int> side_apex;     // per side, the apex of its fan (-1 unset)
  LinkEdges edges;
  std::vector<int> bedge_side = std::vector<int>(kMaxLinkVertices * kMaxLinkVertices, -1);  // -> side
  int triangles = 0;
  std::map<std::vector<int>, int>* found = nullptr;  // pattern -> fewest triangles


  int boundary_side(int a, int b) const { return bedge_side[a * kMaxLinkVertices + b]; }

  bool add_triangle(int u, int w, int x, std::vector<int>& undo_apex) {
    const int tri[3] = {u, w, x};
    for (int v : tri) ++count[v];  // undone by remove_triangle, whatever the outcome
    for (int v : tri) {
      if (kind[v] == 0 && count[v] > kMaxType) return false;
      if (kind[v] == 1 && count[v] > 2) return false;
    }
    const int e[3][3] = {{u, w, x}, {w, x, u}, {x, u, w}};
    for (const auto& ed : e) {
      int s = boundary_side(ed[0], ed[1]);
      if (s < 0) continue;
      if (side_apex[s] < 0) {
        side_apex[s] = ed[2];
        undo_apex.push_back(s);
      } else if (side_apex[s] != ed[2]) {
        return false;
      }
    }
    return true;
  }

  void remove_triangle(int u, int w, int x, const std::vector<int>& undo_apex) {
    --count[u], --count[w], --count[x];
    for (int s : undo_apex) side_apex[s] = -1;
  }

  void record() {
    for (std::size_t v = 0; v < kind.size(); ++v)
      if (kind[v] == 1 && count[v] != 2) return;
    std::vector<int> t(count.begin(), count.begin() + n);
    auto [it, fresh] = found->emplace(t, triangles);
    if (!fresh) it->second = std::min(it->second, triangles);
  }

  int lower_bound(const std::vector<std::vector<int>>& regions) const {
    int lb = triangles;
    for (const auto& r : regions) lb += static_cast<int>(r.size()) - 2;
    return lb;
  }

  void search(std::vector<std::vector<int>>& regions) {
    if (regions.empty()) {
      record();
      return;
    }
    if (lower_bound(regions) > max_tri) return;
    std::vector<int> R = std::move(regions.back());
    regions.pop_back();
    const int u = R[0], w = R[1];
    const int len = static_cast<int>(R.size());
    // (a) apex on the region.
    for (int j = 2; j < len; ++j) {
      const int x = R[j];
      bool new_wx = j != 2, new_xu = j != len - 1;
      if (new_wx && edges.has(w, x)) continue;
      if (new_xu && edges.has(x, u)) continue;
      std::vector<int> undo;
      ++triangles;
      if (add_triangle(u, w, x, undo)) {
        if (new_wx) edges.insert(w, x);
        if (new_xu) edges.insert(x, u);
        std::size_t base = regions.size();
        if (j > 2) regions.emplace_back(R.begin() + 1, R.begin() + j + 1);  // w .. x
        if (j < len - 1) {
          std::vector<int> r2(R.begin() + j, R.end());
          r2.push_back(u);  // x .. last, u
          regions.push_back(std::move(r2));
        }
        search(regions);
        regions.resize(base);
        if (new_wx) edges.erase(w, x);
        if (new_xu) edges.erase(x, u);
      }
      remove_triangle(u, w, x, undo);
      --triangles;
    }
    // (b) a new interior vertex.
    if (lower_bound(regions) + (len - 1) <= max_tri) {
      const int x = static_cast<int>(kind.size());
      kind.push_back(2);
      count.push_back(0);
      std::vector<int> undo;
      ++triangles;
      if (add_triangle(u, w, x, undo)) {
        edges.insert(w, x);
        edges.insert(x, u);
        std::vector<int> r2;
        r2.push_back(u);
        r2.push_back(x);
        r2.insert(r2.end(), R.begin() + 1, R.end());
        regions.push_back(std::move(r2));
        search(regions);
        regions.pop_back();
        edges.erase(w, x);
        edges.erase(x, u);
      }
      remove_triangle(u, w, x, undo);
      --triangles;
      kind.pop_back();
      count.pop_back();
    }
    regions.push_back(std::move(R));
  }
};

// True when the subdivision vector k (per side) is the smallest of its images under the
// polygon's rotations and reflections. A rotated or reflected polygon's triangulations are
// the rotated or reflected ones, so its patterns are the same up to cyclic symmetry, which
// the table forgets (canonical_cyclic): one representative per orbit is enough.
bool smallest_of_its_orbit(const std::vector<int>& k) {
  const std::size_t n = k.size();
  std::vector<int> v(n);
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t c = 0; c < n; ++c) v[c] = k[(c + r) % n];
    if (v < k) return false;
    // Reflection: side c (corners c, c+1) goes to side n-1-c.
    for (std::size_t c = 0; c < n; ++c) v[c] = k[(2 * n - 1 - c + r) % n];
    if (v < k) return false;
  }
  return true;
}

// The next subdivision vector in base 3 (false after the last one).
bool next_subdivision(std::vector<int>& k) {
  std::size_t i = 0;
  while (i < k.size() && k[i] == 2) k[i++] = 0;
  if (i == k.size()) return false;
  ++k[i];
  return true;
}

// Patterns found, each up to cyclic symmetry (one orbit member per subdivision orbit).
std::map<std::vector<int>, int> derive(int n) {
  std::map<std::vector<int>, int> found;
  // Subdivisions per side: 0, 1 or 2 (a fan from a corner apex adds k+1 <= 3 triangles at
  // it; from an interior apex k = 1 already gives every configuration k >= 2 gives).
  std::vector<int> k(n, 0);
  do {
    if (!smallest_of_its_orbit(k)) continue;
    LinkSearch s;
    s.n = n;
    s.max_tri = derived_max_hexes(n);
    s.found = &found;
    std::vector<int> cycle;
    for (int c = 0; c < n; ++c) {
      s.kind.push_back(0);
      s.count.push_back(0);
      cycle.push_back(c);
    }
    std::vector<int> poly;  // the link polygon, counter-clockwise
    for (int c = 0; c < n; ++c) {
      poly.push_back(c);
      for (int j = 0; j < k[c]; ++j) {
        poly.push_back(static_cast<int>(s.kind.size()));
        s.kind.push_back(1);
        s.count.push_back(0);
      }
    }
    s.side_apex.assign(n, -1);
    {
      int side = 0;
      for (std::size_t i = 0; i < poly.size(); ++i) {
        int a = poly[i], b = poly[(i + 1) % poly.size()];
        if (s.kind[a] == 0) side = a;
        s.edges.insert(a, b);
        s.bedge_side[a * kMaxLinkVertices + b] = s.bedge_side[b * kMaxLinkVertices + a] = side;
      }
    }
    std::vector<std::vector<int>> regions{poly};
    s.search(regions);
  } while (next_subdivision(k));
  return found;
}

}  // namespace

int derived_max_hexes(int valence) { return valence <= 4 ? 3 * valence + 2 : 2 * valence + 4; }

const std::vector<VertexType>& derived_vertex_types(int valence) {
  static std::mutex m;
  static std::map<int, std::vector<VertexType>> cache;
  std::lock_guard<std::mutex> lock(m);
  auto it = cache.find(valence);
  if (it != cache.end()) return it->second;
  std::vector<VertexType> table;
  if (valence >= 3 && valence <= kMaxDerivedValence) {
    std::map<std::vector<int>, int> canon;  // canonical pattern -> fewest hexes
    for (const auto& [t, h] : derive(valence)) {
      auto c = canonical_cyclic(t);
      auto [ci, fresh] = canon.emplace(c, h);
      if (!fresh) ci->second = std::min(ci->second, h);
    }
    for (const auto& [p, h] : canon) {
      std::string name = "V" + std::to_string(valence) + pattern_string(p);
      for (const auto& pt : paper_vertex_types())
        if (cyclic_match(pt.pattern, p)) name = pt.name;
      table.push_back({name, p, h});
    }
  }
  return cache.emplace(valence, std::move(table)).first->second;
}

const std::vector<VertexType>& vertex_types(Rules rules, int valence) {
  static const std::vector<VertexType> none;
  if (rules == Rules::derived) return derived_vertex_types(valence);
  static std::map<int, std::vector<VertexType>> by_valence = [] {
    std::map<int, std::vector<VertexType>> m;
    for (const auto& t : paper_vertex_types()) m[static_cast<int>(t.pattern.size())].push_back(t);
    return m;
  }();
  auto it = by_valence.find(valence);
  return it == by_valence.end() ? none : it->second;
}

const VertexType* match_vertex_type(Rules rules, const std::vector<int>& types) {
  for (const auto& t : vertex_types(rules, static_cast<int>(types.size())))
    if (cyclic_match(t.pattern, types)) return &t;
  return nullptr;
}

}  // namespace funsheet::classify
