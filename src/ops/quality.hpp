#pragma once
// Element quality as Verdict defines it for hexahedra (Knupp 2000; Stimpson et al., "The
// Verdict geometric quality library", 2007): at each of the 8 corners the frame of the three
// edge vectors leaving it (ref::kJacobianFrame), and at the centre the three principal axes.
//   Jacobian        = min over the 9 frames of det(frame) (centre: det / 64)
//   scaled Jacobian = min over the 9 frames of det(frame) / (|a| |b| |c|), in [-1, 1]
// The bar of the field is scaled Jacobian > 0 everywhere (paper step 6); good block meshes
// of simple parts reach > 0.5.
#include <array>
#include <vector>

#include "mesh/hex_mesh.hpp"

namespace funsheet {

/// Verdict's hex Jacobian of hex h (minimum corner/centre Jacobian).
double hex_jacobian(const HexMesh& mesh, Index h);

/// Verdict's hex scaled Jacobian of every hex (mesh/validity.hpp: scaled_jacobian).
std::vector<double> hex_scaled_jacobians(const HexMesh& mesh);

/// Histogram of scaled Jacobians: kHistogramBins equal bins over [-1, 1]; bin i holds the
/// values in [-1 + i w, -1 + (i+1) w) with w = 2 / kHistogramBins, the last bin also holds 1.
inline constexpr int kHistogramBins = 20;

struct QualitySummary {
  Index hexes = 0;
  double min_scaled_jacobian = 0;   // 0 for an empty mesh
  double max_scaled_jacobian = 0;
  double mean_scaled_jacobian = 0;
  double min_jacobian = 0;
  Index worst_hex = kNone;          // a hex attaining the minimum scaled Jacobian
  Index inverted = 0;               // hexes with scaled Jacobian <= 0
  std::array<Index, kHistogramBins> histogram{};

  static double bin_lower(int i) { return -1.0 + 2.0 * i / kHistogramBins; }
};

QualitySummary summarize_quality(const HexMesh& mesh);

}  // namespace funsheet
