#pragma once
// The ONE reference-hex table (paper Fig. 1), VTK node order. Everything else (topology,
// sheets, chords, capture, pillow, extraction) derives from it; spec/unit/reference_hex_test
// checks it by property.
//
//        7-------6          reference coordinates:
//       /|      /|            0 (0,0,0)  1 (1,0,0)  2 (1,1,0)  3 (0,1,0)
//      4-------5 |            4 (0,0,1)  5 (1,0,1)  6 (1,1,1)  7 (0,1,1)
//      | 3-----|-2
//      |/      |/           edge group g holds the 4 edges parallel to axis g (x, y, z);
//      0-------1            face 2a and 2a+1 are the opposite faces orthogonal to axis a.
#include <array>

#include "mesh/hex_mesh.hpp"

namespace funsheet::ref {

/// Local edges: edge 4g+k is the k-th edge of parallel group g (paper's E1, E2, E3).
inline constexpr std::array<std::array<int, 2>, 12> kEdges{{
    {0, 1}, {3, 2}, {4, 5}, {7, 6},  // group 0: along x
    {0, 3}, {1, 2}, {4, 7}, {5, 6},  // group 1: along y
    {0, 4}, {1, 5}, {2, 6}, {3, 7},  // group 2: along z
}};
constexpr int edge_group(int local_edge) { return local_edge / 4; }

/// Local faces, each listed counter-clockwise seen from outside the hex (outward normal by
/// the right-hand rule). Faces 2a, 2a+1 are orthogonal to axis a (the paper's F1, F2, F3):
/// a sheet of edge group a runs parallel to them; a chord through them runs along axis a.
inline constexpr std::array<std::array<int, 4>, 6> kFaces{{
    {0, 4, 7, 3}, {1, 2, 6, 5},  // x = 0, x = 1
    {0, 1, 5, 4}, {3, 7, 6, 2},  // y = 0, y = 1
    {0, 3, 2, 1}, {4, 5, 6, 7},  // z = 0, z = 1
}};
constexpr int face_axis(int local_face) { return local_face / 2; }
constexpr int opposite_face(int local_face) { return local_face ^ 1; }

/// Reference coordinates of the 8 corners.
inline constexpr std::array<std::array<int, 3>, 8> kCorner{{
    {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1},
}};

/// For corner c, its three neighbours along axes x, y, z (the Jacobian frame at c is
/// (n[0]-c, n[1]-c, n[2]-c), right-handed for a positive hex when signs are applied).
/// kCornerNeighbours[c][a] is the corner joined to c by an edge of group a.
inline constexpr std::array<std::array<int, 3>, 8> kCornerNeighbours{{
    {1, 3, 4}, {0, 2, 5}, {3, 1, 6}, {2, 0, 7}, {5, 7, 0}, {4, 6, 1}, {7, 5, 2}, {6, 4, 3},
}};

/// Verdict's corner frames: at corner c the three edge vectors (kJacobianFrame[c][i] - c)
/// form a right-handed frame for every corner of a positively oriented hex. The corner
/// Jacobian is their determinant; the scaled Jacobian divides by the three lengths.
inline constexpr std::array<std::array<int, 3>, 8> kJacobianFrame{{
    {1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3},
}};

/// The local edge (0..11) joining corners a and b, or -1.
constexpr int local_edge(int a, int b) {
  for (int e = 0; e < 12; ++e)
    if ((kEdges[e][0] == a && kEdges[e][1] == b) || (kEdges[e][0] == b && kEdges[e][1] == a))
      return e;
  return -1;
}

/// The two local faces containing local edge e.
constexpr std::array<int, 2> edge_faces(int e) {
  std::array<int, 2> out{-1, -1};
  int n = 0;
  for (int f = 0; f < 6; ++f)
    for (int k = 0; k < 4; ++k) {
      int a = kFaces[f][k], b = kFaces[f][(k + 1) % 4];
      if ((a == kEdges[e][0] && b == kEdges[e][1]) || (a == kEdges[e][1] && b == kEdges[e][0]))
        if (n < 2) out[n++] = f;
    }
  return out;
}

/// The 4 local edges of local face f, in the order of its sides (f[k], f[k+1]).
constexpr std::array<int, 4> face_edges(int f) {
  std::array<int, 4> out{};
  for (int k = 0; k < 4; ++k) out[k] = local_edge(kFaces[f][k], kFaces[f][(k + 1) % 4]);
  return out;
}

}  // namespace funsheet::ref
