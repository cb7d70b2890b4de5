#pragma once
// Shared by the operation tests: a mesh is combinatorially valid (no repeated node, face in
// 3 hexes, non-manifold boundary...; Jacobians are not looked at). Each problem found is
// reported as a test failure.
#include <gtest/gtest.h>

#include "mesh/hex_mesh.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"

namespace funsheet::test {

inline bool combinatorially_valid(const HexMesh& m) {
  Topology t = build_topology(m);
  for (const auto& d : validate(m, t))
    if (is_combinatorial(d.problem)) {
      ADD_FAILURE() << d.message;
      return false;
    }
  return true;
}

}  // namespace funsheet::test
