#include "ops/thex.hpp"

#include <algorithm>
#include <climits>
#include <numeric>

namespace funsheet {

namespace {

// For tet vertex i, three other vertices (a, b, c) such that (i, a, b, c) is an even
// permutation of (0, 1, 2, 3): (pa - pi, pb - pi, pc - pi) is then right-handed for a
// positive tet, and the hex of vertex i takes them as its x, y, z directions.
constexpr int kStar[4][3] = {{1, 2, 3}, {0, 3, 2}, {3, 0, 1}, {2, 1, 0}};

// Local tet edges (pairs of local vertices) and faces (triples), as lookups.
constexpr int kTetEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
int tet_edge(int a, int b) {
  if (a > b) std::swap(a, b);
  for (int e = 0; e < 6; ++e)
    if (kTetEdges[e][0] == a && kTetEdges[e][1] == b) return e;
  return -1;
}
// Local face k is the face opposite local vertex k.
int tet_face(int a, int b, int c) { return 6 - a - b - c; }

double volume6(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3) {
  return dot(p1 - p0, cross(p2 - p0, p3 - p0));
}

/// Unique ids of keys (sorted arrays of size K) given per (tet, local item): returns the id
/// of every (tet, item) and the number of unique keys, numbered in sorted key order.
template <size_t K>
std::vector<Index> number_keys(const std::vector<std::array<Index, K>>& keys, Index& count) {
  std::vector<Index> order(keys.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](Index a, Index b) { return keys[a] < keys[b]; });
  std::vector<Index> id(keys.size());
  count = 0;
  for (size_t i = 0; i < order.size(); ++i) {
    if (i > 0 && keys[order[i]] != keys[order[i - 1]]) ++count;
    id[order[i]] = count;
  }
  if (!keys.empty()) ++count;
  return id;
}

}  // namespace

ThexResult thex(const TetMesh& in, const ThexOptions& opt) {
  const Index nv = static_cast<Index>(in.nodes.size());
  const Index nt = static_cast<Index>(in.tets.size());
  if (nt == 0) throw Error("thex: the tet mesh has no tetrahedra");
  if (in.tagged_triangles.size() != in.triangle_tags.size())
    throw Error("thex: tagged_triangles and triangle_tags differ in size");

  // Positively oriented copies of the tets.
  std::vector<std::array<Index, 4>> tets = in.tets;
  for (Index t = 0; t < nt; ++t) {
    auto& T = tets[t];
    for (int i = 0; i < 4; ++i)
      if (T[i] < 0 || T[i] >= nv)
        throw Error("thex: tet " + std::to_string(t) + " refers to node " +
                    std::to_string(T[i]) + " (out of range)");
    std::array<Index, 4> s = T;
    std::sort(s.begin(), s.end());
    if (std::adjacent_find(s.begin(), s.end()) != s.end())
      throw Error("thex: tet " + std::to_string(t) + " has a repeated vertex");
    double v = volume6(in.nodes[T[0]], in.nodes[T[1]], in.nodes[T[2]], in.nodes[T[3]]);
    if (v == 0.0 || !std::isfinite(v))
      throw Error("thex: tet " + std::to_string(t) + " has zero volume");
    if (v < 0) std::swap(T[2], T[3]);
  }

  // Unique edges and faces.
  std::vector<std::array<Index, 2>> ekeys(6 * static_cast<size_t>(nt));
  std::vector<std::array<Index, 3>> fkeys(4 * static_cast<size_t>(nt));
  for (Index t = 0; t < nt; ++t) {
    const auto& T = tets[t];
    for (int e = 0; e < 6; ++e) {
      Index a = T[kTetEdges[e][0]], b = T[kTetEdges[e][1]];
      ekeys[6 * t + e] = {std::min(a, b), std::max(a, b)};
    }
    for (int f = 0; f < 4; ++f) {
      std::array<Index, 3> k;
      for (int j = 0, n = 0; j < 4; ++j)
        if (j != f) k[n++] = T[j];
      std::sort(k.begin(), k.end());
      fkeys[4 * t + f] = k;
    }
  }
  Index ne = 0, nf = 0;
  std::vector<Index> eid = number_keys(ekeys, ne), fid = number_keys(fkeys, nf);

  ThexResult r;
  r.first_edge_node = nv;
  r.first_face_node = nv + ne;
  r.first_tet_node = nv + ne + nf;
  HexMesh& m = r.mesh;
  m.nodes.resize(static_cast<size_t>(nv) + ne + nf + nt);
  std::copy(in.nodes.begin(), in.nodes.end(), m.nodes.begin());
  for (Index t = 0; t < nt; ++t) {
    const auto& T = tets[t];
    const Vec3 p[4] = {in.nodes[T[0]], in.nodes[T[1]], in.nodes[T[2]], in.nodes[T[3]]};
    for (int e = 0; e < 6; ++e)
      m.nodes[nv + eid[6 * t + e]] = (p[kTetEdges[e][0]] + p[kTetEdges[e][1]]) * 0.5;
    for (int f = 0; f < 4; ++f) {
      Vec3 c{};
      for (int j = 0; j < 4; ++j)
        if (j != f) c += p[j];
      m.nodes[nv + ne + fid[4 * t + f]] = c / 3.0;
    }
    m.nodes[nv + ne + nf + t] = (p[0] + p[1] + p[2] + p[3]) * 0.25;
  }

  // Which tet faces are boundary (in one tet), and the tags of tagged triangles.
  std::vector<Index> face_tets(nf, 0);
  for (Index i = 0; i < 4 * nt; ++i) ++face_tets[fid[i]];
  std::vector<std::pair<std::array<Index, 3>, int>> tags;
  tags.reserve(in.tagged_triangles.size());
  for (size_t i = 0; i < in.tagged_triangles.size(); ++i) {
    auto k = in.tagged_triangles[i];
    std::sort(k.begin(), k.end());
    tags.emplace_back(k, in.triangle_tags[i]);
  }
  std::sort(tags.begin(), tags.end());
  auto tag_of = [&](const std::array<Index, 3>& k) -> const int* {
    auto it = std::lower_bound(tags.begin(), tags.end(), std::make_pair(k, INT_MIN));
    return it != tags.end() && it->first == k ? &it->second : nullptr;
  };
  std::vector<int> face_label(nf, kNoLabel);
  for (Index i = 0; i < 4 * nt; ++i) {
    Index f = fid[i];
    if (face_label[f] != kNoLabel) continue;
    const int* tag = tag_of(fkeys[i]);
    if (face_tets[f] == 1)
      face_label[f] = tag ? *tag : opt.default_boundary_label;
    else if (tag)
      face_label[f] = *tag >= kCutLabelBase ? *tag : kCutLabelBase + *tag;
  }

  // Four hexes per tet. Hex of vertex i with star (a, b, c) along x, y, z:
  //   corner 0 = v_i, 1 = mid(i,a), 3 = mid(i,b), 4 = mid(i,c),
  //   2 = centroid(i,a,b), 5 = centroid(i,a,c), 7 = centroid(i,b,c), 6 = tet centroid.
  // Its faces x=0 {0,4,7,3}, y=0 {0,1,5,4}, z=0 {0,3,2,1} lie on the tet faces (i,b,c),
  // (i,a,c), (i,a,b), i.e. opposite a, b, c; the faces x=1, y=1, z=1 are inside the tet.
  m.hexes.resize(4 * static_cast<size_t>(nt));
  r.labels = FaceLabels(m.hexes.size(), {kNoLabel, kNoLabel, kNoLabel, kNoLabel, kNoLabel, kNoLabel});
  r.hex_vertex.resize(m.hexes.size());
  for (Index t = 0; t < nt; ++t) {
    const auto& T = tets[t];
    auto mid = [&](int u, int v) { return nv + eid[6 * t + tet_edge(u, v)]; };
    auto cen = [&](int u, int v, int w) { return nv + ne + fid[4 * t + tet_face(u, v, w)]; };
    for (int i = 0; i < 4; ++i) {
      int a = kStar[i][0], b = kStar[i][1], c = kStar[i][2];
      Index h = 4 * t + i;
      m.hexes[h] = {T[i],         mid(i, a),    cen(i, a, b), mid(i, b),
                    mid(i, c),    cen(i, a, c), nv + ne + nf + t, cen(i, b, c)};
      r.hex_vertex[h] = T[i];
      r.labels[h][0] = face_label[fid[4 * t + a]];
      r.labels[h][2] = face_label[fid[4 * t + b]];
      r.labels[h][4] = face_label[fid[4 * t + c]];
    }
  }
  return r;
}

}  // namespace funsheet
