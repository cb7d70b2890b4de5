#pragma once
// A hex mesh with its dual and its association on a model, built once: the chain every
// definition after Def. 8 reads (topology -> primal sheets, Def. 3 -> primal chords, Def. 4 ->
// association, Def. 8 -> MeshOnModel, Defs. 9-10). Used by the generator's checks and the CLI
// (`check` and `sheets` keep their own, cli/analysis.hpp: they validate between the topology
// and the dual, and free what their output does not read).
#include <utility>

#include "dual/sheets.hpp"
#include "fundamental/association.hpp"
#include "fundamental/fundamental.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/labels.hpp"
#include "mesh/topology.hpp"

namespace funsheet {

/// Not copyable or movable: `on_model` refers to the members before it (and to `mesh`, which
/// must outlive it).
struct MeshAnalysis {
  const HexMesh& mesh;
  Topology topo;
  Sheets sheets;
  Chords chords;
  Association assoc;
  MeshOnModel on_model;

  /// The association given by face labels (the generator's, a file's).
  MeshAnalysis(const HexMesh& m, const FaceLabels& labels)
      : MeshAnalysis(m, build_topology(m), [&](const Topology& t) { return association_from_labels(m, t, labels); }) {}

  /// The association computed from the topology (inferred, or on a model).
  template <class Associate>
  MeshAnalysis(const HexMesh& m, Topology t, Associate associate)
      : mesh(m),
        topo(std::move(t)),
        sheets(primal_sheets(mesh, topo)),
        chords(primal_chords(mesh, topo, sheets)),
        assoc(associate(topo)),
        on_model(mesh, topo, sheets, chords, assoc) {}

  MeshAnalysis(const MeshAnalysis&) = delete;
  MeshAnalysis& operator=(const MeshAnalysis&) = delete;
};

}  // namespace funsheet
