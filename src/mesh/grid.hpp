#pragma once
// Structured meshes: box grids and conforming unions of unit cells (L shapes, notches...).
// Used by tests, property generators and the figures.
#include <array>
#include <vector>

#include "mesh/hex_mesh.hpp"

namespace funsheet {

/// An nx x ny x nz grid of the box [0,size.x] x [0,size.y] x [0,size.z], positive hexes.
HexMesh box_grid(int nx, int ny, int nz, Vec3 size = {1, 1, 1});

/// The conforming mesh of a set of unit cells (i, j, k) of Z^3 (cell (i,j,k) spans
/// [i,i+1] x [j,j+1] x [k,k+1]); nodes shared between cells. Duplicate cells are ignored.
HexMesh voxel_mesh(const std::vector<std::array<int, 3>>& cells);

}  // namespace funsheet
