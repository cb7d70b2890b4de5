#include "mesh/grid.hpp"

#include <algorithm>
#include <map>

namespace funsheet {

HexMesh box_grid(int nx, int ny, int nz, Vec3 size) {
  if (nx < 1 || ny < 1 || nz < 1) throw Error("box_grid: every dimension must be >= 1");
  HexMesh m;
  auto id = [&](int i, int j, int k) { return static_cast<Index>((k * (ny + 1) + j) * (nx + 1) + i); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        m.nodes.push_back({size.x * i / nx, size.y * j / ny, size.z * k / nz});
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        m.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                           id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                           id(i, j + 1, k + 1)});
  return m;
}

HexMesh voxel_mesh(const std::vector<std::array<int, 3>>& cells_in) {
  std::vector<std::array<int, 3>> cells = cells_in;
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  HexMesh m;
  std::map<std::array<int, 3>, Index> node_id;
  auto node = [&](int i, int j, int k) {
    auto [it, fresh] = node_id.try_emplace({i, j, k}, m.num_nodes());
    if (fresh) m.nodes.push_back({double(i), double(j), double(k)});
    return it->second;
  };
  for (auto [i, j, k] : cells)
    m.hexes.push_back({node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k), node(i, j + 1, k),
                       node(i, j, k + 1), node(i + 1, j, k + 1), node(i + 1, j + 1, k + 1),
                       node(i, j + 1, k + 1)});
  return m;
}

}  // namespace funsheet
