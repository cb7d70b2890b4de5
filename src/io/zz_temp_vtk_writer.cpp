// TEMPORARY (branch figures only): a minimal VTK legacy writer so that `funsheet example`
// links before the io branch lands on main. Deleted when main has io::write_hex_mesh.
#include <cstdio>
#include <fstream>

#include "io/mesh_io.hpp"

namespace funsheet::io {

void atomic_write(const std::string& path, const std::function<void(std::ostream&)>& body) {
  std::string tmp = path + ".tmp";
  try {
    std::ofstream os(tmp);
    if (!os) throw Error(path + ": cannot open for writing");
    body(os);
    os.close();
    if (!os) throw Error(path + ": write failed");
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw Error(path + ": cannot rename");
}

void write_hex_mesh(const std::string& path, const HexMesh& m, const Fields& fields) {
  atomic_write(path, [&](std::ostream& os) {
    os.precision(17);
    os << "# vtk DataFile Version 3.0\nfunsheet\nASCII\nDATASET UNSTRUCTURED_GRID\n";
    os << "POINTS " << m.num_nodes() << " double\n";
    for (const auto& p : m.nodes) os << p.x << " " << p.y << " " << p.z << "\n";
    os << "CELLS " << m.num_hexes() << " " << 9 * m.num_hexes() << "\n";
    for (const auto& h : m.hexes) {
      os << 8;
      for (Index n : h) os << " " << n;
      os << "\n";
    }
    os << "CELL_TYPES " << m.num_hexes() << "\n";
    for (Index h = 0; h < m.num_hexes(); ++h) os << "12\n";
    if (!fields.cell.empty()) os << "CELL_DATA " << m.num_hexes() << "\n";
    for (const auto& f : fields.cell) {
      os << "SCALARS " << f.name << (f.integer ? " int " : " double ") << f.components
         << "\nLOOKUP_TABLE default\n";
      for (double v : f.values) os << (f.integer ? static_cast<double>(static_cast<long>(v)) : v) << "\n";
    }
  });
}

}  // namespace funsheet::io
