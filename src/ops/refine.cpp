#include "ops/refine.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <string>

#include "mesh/reference_hex.hpp"

namespace funsheet {

namespace {

// A lattice point of a hex is identified, independently of the hex, by its trilinear weights
// on the global nodes: integer weights summing to k^3, zero on the corners it does not depend
// on. A point on an edge depends on 2 nodes, on a face on 4, inside on 8. Two hexes sharing
// a face give its points the same weights, hence the same key: the refinement conforms.
using Key = std::array<std::pair<Index, long>, 4>;

}  // namespace

Refined refine(const HexMesh& mesh, const FaceLabels& labels, int k) {
  if (k < 1) throw Error("refine: k must be >= 1 (got " + std::to_string(k) + ")");
  if (k > 64) throw Error("refine: k = " + std::to_string(k) + " is too large (at most 64)");
  if (!labels.empty() && labels.size() != mesh.hexes.size())
    throw Error("refine: " + std::to_string(labels.size()) + " face labels for " +
                std::to_string(mesh.hexes.size()) + " hexes");
  const long k3 = static_cast<long>(k) * k * k;
  Refined r;
  r.mesh.nodes = mesh.nodes;  // corners keep their ids
  r.mesh.hexes.reserve(mesh.hexes.size() * k3);
  r.parent.reserve(mesh.hexes.size() * k3);
  if (!labels.empty()) r.labels.reserve(mesh.hexes.size() * k3);
  std::map<Key, Index> shared;  // edge and face points

  std::vector<Index> lattice((k + 1) * (k + 1) * (k + 1));
  auto at = [&](int i, int j, int l) -> Index& { return lattice[(l * (k + 1) + j) * (k + 1) + i]; };

  for (Index h = 0; h < mesh.num_hexes(); ++h) {
    const Hex& x = mesh.hexes[h];
    for (int l = 0; l <= k; ++l)
      for (int j = 0; j <= k; ++j)
        for (int i = 0; i <= k; ++i) {
          const int q[3] = {i, j, l};
          // Weight of corner c: product over axes of q (corner coordinate 1) or k - q (0).
          std::array<std::pair<Index, long>, 8> w;
          w.fill({std::numeric_limits<Index>::max(), 0});  // unused slots sort last
          int nz = 0;
          Vec3 p{0, 0, 0};
          for (int c = 0; c < 8; ++c) {
            long wc = 1;
            for (int a = 0; a < 3; ++a) wc *= ref::kCorner[c][a] ? q[a] : k - q[a];
            if (wc == 0) continue;
            w[nz++] = {x[c], wc};
            p += mesh.nodes[x[c]] * (double(wc) / double(k3));
          }
          Index id;
          if (nz == 1) {
            id = w[0].first;  // an input corner
          } else if (nz == 8) {
            id = r.mesh.add_node(p);  // strictly inside: seen by this hex only
          } else {
            Key key;
            key.fill({kNone, 0});
            std::sort(w.begin(), w.end());
            std::copy(w.begin(), w.begin() + nz, key.begin());
            auto [it, fresh] = shared.try_emplace(key, kNone);
            if (fresh) it->second = r.mesh.add_node(p);
            id = it->second;
          }
          at(i, j, l) = id;
        }
    for (int l = 0; l < k; ++l)
      for (int j = 0; j < k; ++j)
        for (int i = 0; i < k; ++i) {
          Hex s;
          for (int c = 0; c < 8; ++c)
            s[c] = at(i + ref::kCorner[c][0], j + ref::kCorner[c][1], l + ref::kCorner[c][2]);
          r.mesh.add_hex(s);
          r.parent.push_back(h);
          if (!labels.empty()) {
            // Local face 2a (2a+1) of the sub-hex lies on the parent's face 2a (2a+1) when
            // the sub-hex is first (last) along axis a; otherwise it is a new inner face.
            const int q[3] = {i, j, l};
            std::array<int, 6> lab;
            for (int a = 0; a < 3; ++a) {
              lab[2 * a] = q[a] == 0 ? labels[h][2 * a] : kNoLabel;
              lab[2 * a + 1] = q[a] == k - 1 ? labels[h][2 * a + 1] : kNoLabel;
            }
            r.labels.push_back(lab);
          }
        }
  }
  return r;
}

}  // namespace funsheet
