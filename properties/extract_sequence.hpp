#pragma once
// Shared by the tests of extract_sheets (spec/unit and properties/): a sequence of single
// extractions of a set of sheets, and a result mesh named by the input's nodes and hexes,
// so that two results can be compared "up to node renaming".
#include <numeric>
#include <vector>

#include "dual/sheets.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"
#include "mesh/topology.hpp"
#include "ops/extract.hpp"

namespace funsheet::test {

/// A result mesh seen from the input: each of its nodes named by the smallest input node
/// that went to it, each of its hexes by the input hex it comes from.
struct Named {
  std::vector<Hex> hexes;                  // per input hex (all kNone: removed)
  std::vector<std::array<int, 6>> labels;  // per input hex
};

inline Named name_by_input(const HexMesh& in, const HexMesh& out, const FaceLabels& out_labels,
                    const std::vector<Index>& node_map, const std::vector<Index>& hex_map) {
  std::vector<Index> name(out.num_nodes(), kNone);
  for (Index n = in.num_nodes() - 1; n >= 0; --n)
    if (node_map[n] != kNone) name[node_map[n]] = n;
  Named r;
  r.hexes.assign(in.hexes.size(), Hex{kNone, kNone, kNone, kNone, kNone, kNone, kNone, kNone});
  r.labels.assign(in.hexes.size(), {kNoLabel, kNoLabel, kNoLabel, kNoLabel, kNoLabel, kNoLabel});
  for (Index h = 0; h < in.num_hexes(); ++h) {
    if (hex_map[h] == kNone) continue;
    for (int k = 0; k < 8; ++k) r.hexes[h][k] = name[out.hexes[hex_map[h]][k]];
    r.labels[h] = out_labels[hex_map[h]];
  }
  return r;
}

struct Sequence {
  ExtractRefusal refusal = ExtractRefusal::None;
  std::string message;
  HexMesh mesh;
  FaceLabels labels;
  std::vector<Index> node_map, hex_map;  // input -> result, composed over the steps
};

/// Single extractions of `set` (sheet ids of `in`) in `order`; each sheet is followed through
/// the earlier steps by its (hex, edge group) pairs.
inline Sequence extract_in_sequence(const HexMesh& in, const FaceLabels& L, const Sheets& S, const std::vector<Index>& set,
                             const std::vector<size_t>& order) {
  Sequence q;
  q.mesh = in;
  q.labels = L;
  q.node_map.resize(in.nodes.size());
  q.hex_map.resize(in.hexes.size());
  std::iota(q.node_map.begin(), q.node_map.end(), 0);
  std::iota(q.hex_map.begin(), q.hex_map.end(), 0);
  for (size_t i : order) {
    const Index s0 = set[i];
    Index h = kNone;
    int g = 0;
    for (Index x : S.sheet_hexes[s0]) {
      if (q.hex_map[x] == kNone) continue;
      h = q.hex_map[x];
      g = S.hex_sheet[x][0] == s0 ? 0 : (S.hex_sheet[x][1] == s0 ? 1 : 2);
      break;
    }
    if (h == kNone) {  // every hex of it went with other sheets (then refused before)
      q.refusal = ExtractRefusal::RemovesOtherSheet;
      q.message = "sheet gone";
      return q;
    }
    const Topology t = build_topology(q.mesh);
    const Sheets now = primal_sheets(q.mesh, t);
    ExtractResult r = extract_sheet(q.mesh, q.labels, t, now, now.hex_sheet[h][g]);
    if (!r.ok()) {
      q.refusal = r.refusal;
      q.message = r.message;
      return q;
    }
    for (Index& n : q.node_map) n = r.node_map[n];
    for (Index& x : q.hex_map)
      if (x != kNone) x = r.hex_map[x];
  }
  return q;
}

}  // namespace funsheet::test
