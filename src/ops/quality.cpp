#include "ops/quality.hpp"

#include <algorithm>
#include <limits>

#include "mesh/validity.hpp"

namespace funsheet {

double hex_jacobian(const HexMesh& mesh, Index h) {
  double j = std::numeric_limits<double>::infinity();
  for (int c = 0; c <= 8; ++c) j = std::min(j, corner_jacobian(mesh, h, c));
  return j;
}

std::vector<double> hex_scaled_jacobians(const HexMesh& mesh) {
  std::vector<double> s(mesh.hexes.size());
  for (Index h = 0; h < mesh.num_hexes(); ++h) s[h] = scaled_jacobian(mesh, h);
  return s;
}

QualitySummary summarize_quality(const HexMesh& mesh) {
  QualitySummary q;
  q.hexes = mesh.num_hexes();
  if (q.hexes == 0) return q;
  q.min_scaled_jacobian = std::numeric_limits<double>::infinity();
  q.max_scaled_jacobian = -std::numeric_limits<double>::infinity();
  q.min_jacobian = std::numeric_limits<double>::infinity();
  double sum = 0;
  for (Index h = 0; h < q.hexes; ++h) {
    double s = scaled_jacobian(mesh, h);
    sum += s;
    if (s < q.min_scaled_jacobian) {
      q.min_scaled_jacobian = s;
      q.worst_hex = h;
    }
    q.max_scaled_jacobian = std::max(q.max_scaled_jacobian, s);
    q.min_jacobian = std::min(q.min_jacobian, hex_jacobian(mesh, h));
    if (!(s > 0)) ++q.inverted;
    int bin = static_cast<int>((s + 1.0) / 2.0 * kHistogramBins);
    q.histogram[std::clamp(bin, 0, kHistogramBins - 1)]++;
  }
  q.mean_scaled_jacobian = sum / q.hexes;
  return q;
}

}  // namespace funsheet
