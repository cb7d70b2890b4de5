#include "ops/extract_rules.hpp"

#include <algorithm>
#include <set>

#include "ops/entity.hpp"

namespace funsheet::extract_rules {

std::string entity_text(const std::vector<int>& s) {
  if (s.empty()) return "the volume";
  std::string out = s.size() == 1 ? "surface " : (s.size() == 2 ? "curve of surfaces " : "vertex of surfaces ");
  for (size_t i = 0; i < s.size(); ++i) out += (i ? "," : "") + std::to_string(s[i]);
  return out;
}

bool subset(const std::vector<int>& a, const std::vector<int>& b) {
  return std::includes(b.begin(), b.end(), a.begin(), a.end());
}

bool may_merge(const std::vector<int>& a, const std::vector<int>& b) {
  return (subset(a, b) || subset(b, a)) && !(is_vertex(a) && is_vertex(b));
}

std::string thin_part_message(Index hex, const std::string& sheet, const char* act) {
  return "hex " + std::to_string(hex) + " of " + sheet + " has both faces across the sheet on the boundary: the " +
         act + " would flatten a one-hex-thick part of the mesh";
}

int glued_label(int label_a, bool a_on_boundary, int label_b, bool b_on_boundary) {
  if (a_on_boundary != b_on_boundary) return a_on_boundary ? label_a : label_b;
  return label_a != kNoLabel ? label_a : label_b;
}

std::vector<size_t> glued_boundary_faces(KeyedFaces& faces, size_t cap) {
  std::sort(faces.begin(), faces.end());
  std::vector<size_t> glued;
  for (size_t i = 1; i < faces.size() && glued.size() < cap; ++i)
    if (faces[i].first == faces[i - 1].first) glued.push_back(i);
  return glued;
}

ExtractRefusal refusal_for(Problem p) {
  return p == Problem::RepeatedNode   ? ExtractRefusal::DegenerateHex
         : p == Problem::DuplicateHex ? ExtractRefusal::DuplicateHex
                                      : ExtractRefusal::InvalidResult;
}

std::vector<Diagnostic> combinatorial_problems(const HexMesh& result, const Topology& t2, size_t cap) {
  auto rank = [](Problem p) { return p == Problem::RepeatedNode ? 0 : (p == Problem::DuplicateHex ? 1 : 2); };
  std::vector<Diagnostic> diags = validate(result, t2, cap);
  std::erase_if(diags, [](const Diagnostic& d) { return !is_combinatorial(d.problem); });
  std::stable_sort(diags.begin(), diags.end(),
                   [&](const Diagnostic& a, const Diagnostic& b) { return rank(a.problem) < rank(b.problem); });
  return diags;
}

std::vector<Index> inverse_hex_map(const std::vector<Index>& hex_map, Index result_hexes) {
  std::vector<Index> input_hex(result_hexes, kNone);
  for (Index h = 0; h < static_cast<Index>(hex_map.size()); ++h)
    if (hex_map[h] != kNone) input_hex[hex_map[h]] = h;
  return input_hex;
}

std::vector<Index> new_low_valence_edges(const Topology& t, const Topology& t2, const std::vector<Index>& input_hex,
                                         size_t cap) {
  std::vector<Index> edges;
  for (Index e = 0; e < t2.num_edges() && edges.size() < cap; ++e)
    if (!t2.is_boundary_edge[e] && t2.edge_hexes[e].size() < 3 && !input_had_low_valence_edge(t, t2, input_hex, e))
      edges.push_back(e);
  return edges;
}

SheetFates sheet_fates(const Sheets& S, const Sheets& S2, const std::vector<Index>& hex_map,
                       const std::vector<char>& extracted, size_t cap) {
  SheetFates x;
  std::vector<Index> from(S2.count(), kNone), first_hex(S2.count(), kNone);  // result sheet -> input
  std::vector<Index> image(S.count(), kNone);                                 // input sheet -> result
  std::set<std::pair<Index, Index>> reported;
  size_t merges = 0, splits = 0;
  for (Index h = 0; h < static_cast<Index>(hex_map.size()); ++h) {
    const Index nh = hex_map[h];
    if (nh == kNone) continue;
    for (int g = 0; g < 3; ++g) {
      const Index o = S.hex_sheet[h][g], n = S2.hex_sheet[nh][g];
      if (from[n] == kNone) {
        from[n] = o;
        first_hex[n] = h;
      } else if (from[n] != o && merges < cap && reported.insert({std::min(o, from[n]), std::max(o, from[n])}).second) {
        ++merges;
        x.changes.push_back({false, o, from[n], first_hex[n], h});
      }
      if (image[o] == kNone) {
        image[o] = n;
      } else if (image[o] != n && splits < cap && reported.insert({o, kNone}).second) {
        ++splits;
        x.changes.push_back({true, o, kNone, kNone, h});
      }
    }
  }
  for (Index o = 0; o < S.count() && x.vanished.size() < cap; ++o)
    if (!extracted[o] && image[o] == kNone) x.vanished.push_back(o);
  return x;
}

std::map<int, std::vector<Index>> boundary_surfaces(const Topology& t, const FaceLabels& labels) {
  std::map<int, std::vector<Index>> on;
  for (Index f : t.boundary_faces) {
    const HexFace& hf = t.face_hexes[f][0];
    const int l = labels[hf.hex][hf.local];
    if (is_surface_label(l)) on[l].push_back(hf.hex);
  }
  return on;
}

std::map<int, std::vector<Index>> lost_surfaces(const Topology& t, const FaceLabels& labels, const Topology& t2,
                                                const FaceLabels& result_labels) {
  std::map<int, std::vector<Index>> lost = boundary_surfaces(t, labels);
  const std::map<int, std::vector<Index>> after = boundary_surfaces(t2, result_labels);
  std::erase_if(lost, [&](const auto& l) { return after.count(l.first) > 0; });
  return lost;
}

}  // namespace funsheet::extract_rules
