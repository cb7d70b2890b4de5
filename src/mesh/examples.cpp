#include "mesh/examples.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "mesh/grid.hpp"

namespace funsheet {

HexMesh extrude(const QuadMesh2& q, int layers, double height) {
  if (layers < 1) throw Error("extrude: layers must be >= 1");
  HexMesh m;
  const Index n = static_cast<Index>(q.nodes.size());
  for (int l = 0; l <= layers; ++l)
    for (const auto& p : q.nodes) m.add_node({p[0], p[1], height * l / layers});
  for (int l = 0; l < layers; ++l)
    for (const auto& f : q.quads) {
      Index b = l * n, t = (l + 1) * n;
      m.add_hex({b + f[0], b + f[1], b + f[2], b + f[3], t + f[0], t + f[1], t + f[2], t + f[3]});
    }
  return m;
}

QuadMesh2 dual_quad_mesh(int w, int h, const std::vector<ChordPath>& chords) {
  if (w < 2 || h < 2) throw Error("dual_quad_mesh: the domain must be at least 2 x 2");
  // Walls: the unit segments the chords run along. hwall(x, y): (x,y)-(x+1,y);
  // vwall(x, y): (x,y)-(x,y+1).
  std::vector<char> hw((w + 1) * (h + 1), 0), vw((w + 1) * (h + 1), 0);
  auto H = [&](int x, int y) -> char& { return hw[y * (w + 1) + x]; };
  auto V = [&](int x, int y) -> char& { return vw[y * (w + 1) + x]; };
  auto on_boundary = [&](std::array<int, 2> p) { return p[0] == 0 || p[0] == w || p[1] == 0 || p[1] == h; };
  for (size_t c = 0; c < chords.size(); ++c) {
    const ChordPath& path = chords[c];
    const std::string who = "dual_quad_mesh: chord " + std::to_string(c);
    if (path.size() < 2) throw Error(who + " has fewer than 2 points");
    bool closed = path.front() == path.back();
    if (!closed && !(on_boundary(path.front()) && on_boundary(path.back())))
      throw Error(who + " is open but does not end on the domain boundary at both ends");
    for (size_t i = 0; i + 1 < path.size(); ++i) {
      auto [x0, y0] = path[i];
      auto [x1, y1] = path[i + 1];
      if ((x0 != x1) == (y0 != y1)) throw Error(who + " has a segment that is not axis-parallel");
      for (int x = std::min(x0, x1); x < std::max(x0, x1); ++x) {
        if (y0 <= 0 || y0 >= h) throw Error(who + " runs along the domain boundary");
        if (H(x, y0)++) throw Error(who + " overlaps a chord piece");
      }
      for (int y = std::min(y0, y1); y < std::max(y0, y1); ++y) {
        if (x0 <= 0 || x0 >= w) throw Error(who + " runs along the domain boundary");
        if (V(x0, y)++) throw Error(who + " overlaps a chord piece");
      }
    }
  }
  // Regions: flood fill of the unit cells across non-wall sides.
  std::vector<Index> region(w * h, kNone);
  auto cell = [&](int x, int y) { return y * w + x; };
  Index regions = 0;
  for (int s = 0; s < w * h; ++s) {
    if (region[s] != kNone) continue;
    std::vector<int> stack{s};
    region[s] = regions;
    while (!stack.empty()) {
      int c = stack.back();
      stack.pop_back();
      int x = c % w, y = c / w;
      auto visit = [&](int nx, int ny, bool wall) {
        if (nx < 0 || ny < 0 || nx >= w || ny >= h || wall || region[cell(nx, ny)] != kNone) return;
        region[cell(nx, ny)] = regions;
        stack.push_back(cell(nx, ny));
      };
      visit(x + 1, y, V(x + 1, y));
      visit(x - 1, y, V(x, y));
      visit(x, y + 1, H(x, y + 1));
      visit(x, y - 1, H(x, y));
    }
    ++regions;
  }
  // A region must meet the boundary in one run at most (else its node is pinched).
  std::vector<Index> ring;  // boundary cells in counter-clockwise order
  for (int x = 0; x < w; ++x) ring.push_back(region[cell(x, 0)]);
  for (int y = 0; y < h; ++y) ring.push_back(region[cell(w - 1, y)]);
  for (int x = w - 1; x >= 0; --x) ring.push_back(region[cell(x, h - 1)]);
  for (int y = h - 1; y >= 0; --y) ring.push_back(region[cell(0, y)]);
  std::vector<int> runs(regions, 0);
  for (size_t i = 0; i < ring.size(); ++i)
    if (ring[i] != ring[(i + ring.size() - 1) % ring.size()]) ++runs[ring[i]];
  for (Index r = 0; r < regions; ++r)
    if (runs[r] > 1) throw Error("dual_quad_mesh: a region meets the boundary twice (pinched node)");
  // Quads: one per crossing, nodes = the four regions around it, counter-clockwise.
  QuadMesh2 q;
  for (int y = 1; y < h; ++y)
    for (int x = 1; x < w; ++x) {
      int walls = H(x - 1, y) + H(x, y) + V(x, y - 1) + V(x, y);
      if (walls == 3) throw Error("dual_quad_mesh: a chord ends inside the domain (T-junction)");
      if (walls != 4) continue;
      std::array<Index, 4> f{region[cell(x - 1, y - 1)], region[cell(x, y - 1)],
                             region[cell(x, y)], region[cell(x - 1, y)]};
      for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b)
          if (f[a] == f[b])
            throw Error("dual_quad_mesh: crossing (" + std::to_string(x) + "," + std::to_string(y) +
                        ") meets one region twice");
      q.quads.push_back(f);
    }
  // Positions: boundary regions on the boundary (at a domain corner if they hold one),
  // interior regions at their centroid, then Laplacian smoothing of the interior ones.
  std::vector<std::array<double, 3>> acc(regions, {0, 0, 0});  // sum x, sum y, count
  std::vector<char> fixed(regions, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      auto& a = acc[region[cell(x, y)]];
      a[0] += x + 0.5, a[1] += y + 0.5, a[2] += 1;
    }
  q.nodes.resize(regions);
  for (Index r = 0; r < regions; ++r) q.nodes[r] = {acc[r][0] / acc[r][2], acc[r][1] / acc[r][2]};
  std::vector<std::array<double, 3>> bacc(regions, {0, 0, 0});
  auto add_b = [&](Index r, double x, double y) { bacc[r][0] += x, bacc[r][1] += y, bacc[r][2] += 1; };
  for (int x = 0; x < w; ++x) add_b(region[cell(x, 0)], x + 0.5, 0), add_b(region[cell(x, h - 1)], x + 0.5, h);
  for (int y = 0; y < h; ++y) add_b(region[cell(0, y)], 0, y + 0.5), add_b(region[cell(w - 1, y)], w, y + 0.5);
  for (Index r = 0; r < regions; ++r)
    if (bacc[r][2] > 0) q.nodes[r] = {bacc[r][0] / bacc[r][2], bacc[r][1] / bacc[r][2]}, fixed[r] = 1;
  const std::array<std::array<int, 4>, 4> corners{{{0, 0, 0, 0}, {w - 1, 0, w, 0}, {w - 1, h - 1, w, h}, {0, h - 1, 0, h}}};
  for (auto [cx, cy, px, py] : corners) q.nodes[region[cell(cx, cy)]] = {double(px), double(py)};
  std::vector<std::set<Index>> nbr(regions);
  std::vector<char> used(regions, 0);
  for (const auto& f : q.quads)
    for (int k = 0; k < 4; ++k) nbr[f[k]].insert(f[(k + 1) % 4]), nbr[f[(k + 1) % 4]].insert(f[k]), used[f[k]] = 1;
  for (Index r = 0; r < regions; ++r)
    if (!used[r]) throw Error("dual_quad_mesh: a region is in no quad (too few chords)");
  for (int it = 0; it < 40; ++it)
    for (Index r = 0; r < regions; ++r) {
      if (fixed[r]) continue;
      std::array<double, 2> s{0, 0};
      for (Index o : nbr[r]) s[0] += q.nodes[o][0], s[1] += q.nodes[o][1];
      q.nodes[r] = {s[0] / nbr[r].size(), s[1] / nbr[r].size()};
    }
  for (auto& p : q.nodes) p = {p[0] / w, p[1] / w};
  return q;
}

QuadMesh2 ogrid_disc(int core, int rings) {
  if (core < 1 || rings < 1) throw Error("ogrid_disc: core and rings must be >= 1");
  QuadMesh2 q;
  const double s = 0.45 / std::sqrt(2.0) * 1.2;  // half side of the core square
  auto id = [&](int i, int j) { return static_cast<Index>(j * (core + 1) + i); };
  for (int j = 0; j <= core; ++j)
    for (int i = 0; i <= core; ++i) q.nodes.push_back({-s + 2 * s * i / core, -s + 2 * s * j / core});
  for (int j = 0; j < core; ++j)
    for (int i = 0; i < core; ++i) q.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  // Core boundary, counter-clockwise from the corner at 225 degrees.
  std::vector<Index> b;
  for (int i = 0; i < core; ++i) b.push_back(id(i, 0));
  for (int j = 0; j < core; ++j) b.push_back(id(core, j));
  for (int i = core; i > 0; --i) b.push_back(id(i, core));
  for (int j = core; j > 0; --j) b.push_back(id(0, j));
  const int m = static_cast<int>(b.size());
  std::vector<std::vector<Index>> ring(rings + 1);
  ring[0] = b;
  for (int r = 1; r <= rings; ++r)
    for (int k = 0; k < m; ++k) {
      double t = std::numbers::pi * (1.25 + 0.5 * k / core);
      auto p = q.nodes[b[k]];
      double f = double(r) / rings;
      q.nodes.push_back({p[0] + f * (std::cos(t) - p[0]), p[1] + f * (std::sin(t) - p[1])});
      ring[r].push_back(static_cast<Index>(q.nodes.size()) - 1);
    }
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < m; ++k) {
      int k1 = (k + 1) % m;
      q.quads.push_back({ring[r][k], ring[r + 1][k], ring[r + 1][k1], ring[r][k1]});
    }
  return q;
}

QuadMesh2 mapped_disc(int n) {
  if (n < 1) throw Error("mapped_disc: n must be >= 1");
  QuadMesh2 q;
  auto id = [&](int i, int j) { return static_cast<Index>(j * (n + 1) + i); };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      double x = -1 + 2.0 * i / n, y = -1 + 2.0 * j / n;  // square -> disc (elliptical map)
      q.nodes.push_back({x * std::sqrt(1 - y * y / 2), y * std::sqrt(1 - x * x / 2)});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) q.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return q;
}

namespace examples {

HexMesh single_hex() { return box_grid(1, 1, 1); }

HexMesh swept_disc() { return extrude(ogrid_disc(4, 2), 3, 1.2); }

HexMesh chord_grid() { return box_grid(4, 3, 3, {4, 3, 3}); }

HexMesh capture_one_sheet() { return extrude(ogrid_disc(4, 2), 2, 0.8); }

HexMesh capture_many_sheets() { return extrude(mapped_disc(4), 2, 0.8); }

HexMesh swept_pillowed_square(int layers) {
  QuadMesh2 q{{{0, 0}, {3, 0}, {3, 3}, {0, 3}, {1, 1}, {2, 1}, {2, 2}, {1, 2}},
              {{4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
  return extrude(q, layers, layers);
}

HexMesh fig5_self_intersecting() {
  QuadMesh2 q{{{1, .7}, {-.25, .7}, {-1.2, .7}, {-1.2, -1.2}, {1, -1.2}, {1, -.25},
               {-.75, -.25}, {-.25, -.25}, {-.75, -.75}, {-.25, -.75}},
              {{0, 1, 7, 5}, {1, 2, 6, 7}, {9, 8, 3, 4}, {6, 2, 3, 8}, {7, 6, 8, 9}, {5, 7, 9, 4}}};
  return extrude(q, 1, 1);
}

HexMesh l_shape(int r) {
  std::vector<std::array<int, 3>> cells;
  for (int k = 0; k < r; ++k)
    for (int j = 0; j < 2 * r; ++j)
      for (int i = 0; i < 2 * r; ++i)
        if (i < r || j < r) cells.push_back({i, j, k});
  return voxel_mesh(cells);
}

HexMesh self_intersecting() { return fig5_self_intersecting(); }

HexMesh level1_three_surfaces() {
  // A U-shaped chord parallel to the left, top and right sides (a padding layer open at the
  // bottom), two chords each way across it; swept in 3 layers.
  std::vector<ChordPath> chords{
      {{1, 0}, {1, 7}, {7, 7}, {7, 0}},
      {{3, 0}, {3, 8}}, {{5, 0}, {5, 8}},
      {{0, 3}, {8, 3}}, {{0, 5}, {8, 5}},
  };
  return extrude(dual_quad_mesh(8, 8, chords), 3, 0.75);
}


HexMesh level2_one_surface() { return l_shape(2); }

HexMesh level2_two_surfaces() { return inverted_t(); }

HexMesh level3_two_sheets() {
  std::vector<ChordPath> chords{
      {{1, 1}, {7, 1}, {7, 7}, {1, 7}, {1, 1}},
      {{3, 0}, {3, 8}}, {{5, 0}, {5, 8}},
      {{0, 3}, {8, 3}}, {{0, 5}, {8, 5}},
  };
  return extrude(dual_quad_mesh(8, 8, chords), 3, 0.75);
}

HexMesh corner_grid() { return box_grid(3, 3, 3, {3, 3, 3}); }

HexMesh fig11a_vertex_in_two_hexes() {
  HexMesh m = box_grid(2, 1, 1, {2, 1, 1});
  auto node = [](int i, int j, int k) { return (k * 2 + j) * 3 + i; };  // box_grid(2,1,1) ids
  m.nodes[node(1, 0, 0)] = {1, -.5, 0};
  m.nodes[node(1, 0, 1)] = {1, -.5, 2};
  m.nodes[node(1, 1, 1)] = {1, 1, 2};
  return m;
}

HexMesh fig11b_vertex_in_four_hexes() {
  HexMesh m = box_grid(2, 2, 1, {2, 2, 1});
  m.nodes[(1 * 3 + 1) * 3 + 1].z = 2;  // node (1,1,1) of box_grid(2,2,1)
  return m;
}

HexMesh inverted_t() {
  std::vector<std::array<int, 3>> cells;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 8; ++i)
      if (j < 2 || (i >= 2 && i < 6)) cells.push_back({i, j, 0});
  return voxel_mesh(cells);
}

HexMesh vertex4_two_hexes() { return fig11a_vertex_in_two_hexes(); }

HexMesh vertex4_four_hexes() { return fig11b_vertex_in_four_hexes(); }

HexMesh curve_type1() { return box_grid(4, 4, 1, {1, 1, 0.25}); }

HexMesh curve_type2() { return swept_pillowed_square(1); }

HexMesh curve_type3() { return l_shape(2); }

const std::vector<Example>& all() {
  static const std::vector<Example> list{
      {"single_hex", "1", "one hexahedron: three sets of four parallel edges", single_hex},
      {"swept_disc", "2", "an O-grid disc swept in three layers", swept_disc},
      {"chord_grid", "3", "a 4 x 3 x 3 grid: primal chords and the sheets they lie in", chord_grid},
      {"capture_one_sheet", "4a", "O-grid cylinder: one sheet captures the curved surface", capture_one_sheet},
      {"capture_many_sheets", "4b", "mapped cylinder: four sheets share the curved surface", capture_many_sheets},
      {"self_intersecting", "5", "a self-intersecting sheet along the top surface", self_intersecting},
      {"level1_three_surfaces", "6b", "a level 1 sheet capturing three surfaces (U-shaped padding)", level1_three_surfaces},
      {"level2_one_surface", "7a", "an L block: a level 2 sheet capturing the inner wall", level2_one_surface},
      {"level2_two_surfaces", "7b", "an inverted T: one level 2 sheet under both shoulders", level2_two_surfaces},
      {"level3_two_sheets", "8", "a padded square swept: two level 3 sheets along a Type 2 edge", level3_two_sheets},
      {"corner_grid", "6a, 10", "a 3 x 3 x 3 grid: level 1 layers; the corner lies in one hex of three", corner_grid},
      {"vertex4_two_hexes", "11a", "a 4-valent vertex captured by two hexes", vertex4_two_hexes},
      {"vertex4_four_hexes", "11bc", "a 4-valent vertex captured by four hexes", vertex4_four_hexes},
      {"curve_type1", "13a", "cross-section: convex curve in one hex (Type 1)", curve_type1},
      {"curve_type2", "13b", "cross-section: convex curve in two hexes (Type 2)", curve_type2},
      {"curve_type3", "13c", "cross-section: concave curve in three hexes (Type 3)", curve_type3},
  };
  return list;
}

const Example& find(const std::string& name) {
  for (const Example& e : all())
    if (e.name == name) return e;
  std::string known;
  for (const Example& e : all()) known += (known.empty() ? "" : ", ") + e.name;
  throw Error("example: unknown example '" + name + "' (known: " + known + ")");
}

}  // namespace examples
}  // namespace funsheet
