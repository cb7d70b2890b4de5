#pragma once
// Writes the counterexample of a failing property as a VTK legacy file, so it can be opened
// in ParaView. A FailureDump guards a property body: when the body fails (RC_ASSERT throws),
// its destructor writes the case. rapidcheck re-runs ever smaller failing cases while it
// shrinks, and every failure overwrites the file, so what stays is the shrunk counterexample.
// Directory: $FUNSHEET_FAILURE_DIR, else ./funsheet-failures.
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"
#include "mesh/topology.hpp"

namespace funsheet::test {

/// A tiny VTK legacy ASCII writer (hexes = VTK type 12) with the face labels and a marker of
/// the hexes holding the pillow set (or the sheet), as cell data.
inline void write_vtk(const std::string& path, const HexMesh& m, const FaceLabels* labels,
                      const std::vector<int>& marked, const std::string& title) {
  std::ofstream o(path);
  o << "# vtk DataFile Version 3.0\n" << title.substr(0, 250) << "\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  o.precision(17);
  o << "POINTS " << m.nodes.size() << " double\n";
  for (auto& p : m.nodes) o << p.x << " " << p.y << " " << p.z << "\n";
  o << "CELLS " << m.hexes.size() << " " << 9 * m.hexes.size() << "\n";
  for (auto& h : m.hexes) {
    o << 8;
    for (Index n : h) o << " " << n;
    o << "\n";
  }
  o << "CELL_TYPES " << m.hexes.size() << "\n";
  for (size_t i = 0; i < m.hexes.size(); ++i) o << "12\n";
  o << "CELL_DATA " << m.hexes.size() << "\n";
  o << "SCALARS marked int 1\nLOOKUP_TABLE default\n";
  for (size_t i = 0; i < m.hexes.size(); ++i) o << (i < marked.size() ? marked[i] : 0) << "\n";
  if (labels && labels->size() == m.hexes.size())
    for (int k = 0; k < 6; ++k) {
      o << "SCALARS face_label_" << k << " int 1\nLOOKUP_TABLE default\n";
      for (auto& row : *labels) o << row[k] << "\n";
    }
}

class FailureDump {
 public:
  FailureDump(std::string name, const HexMesh& m, const FaceLabels& l, std::vector<HexFace> F,
              std::string what)
      : name_(std::move(name)), mesh_(m), labels_(l), F_(std::move(F)), what_(std::move(what)),
        uncaught_(std::uncaught_exceptions()) {}
  ~FailureDump() {
    if (std::uncaught_exceptions() <= uncaught_) return;
    try {
      const char* d = std::getenv("FUNSHEET_FAILURE_DIR");
      std::filesystem::path dir = d && *d ? d : "funsheet-failures";
      std::filesystem::create_directories(dir);
      std::vector<int> marked(mesh_.hexes.size(), 0);
      for (auto& q : F_)
        if (q.hex >= 0 && q.hex < static_cast<Index>(marked.size())) marked[q.hex] = 1 + q.local;
      write_vtk((dir / (name_ + ".vtk")).string(), mesh_, &labels_, marked, name_ + ": " + what_);
      std::ofstream txt(dir / (name_ + ".txt"));
      txt << what_ << "\n# pillow set / marked quads: hex local_face\n";
      for (auto& q : F_) txt << q.hex << " " << q.local << "\n";
    } catch (...) {
    }
  }

 private:
  std::string name_;
  HexMesh mesh_;
  FaceLabels labels_;
  std::vector<HexFace> F_;
  std::string what_;
  int uncaught_;
};

}  // namespace funsheet::test
