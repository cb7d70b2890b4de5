#pragma once
// A hex mesh with its dual and its association on a model, built once: the chain every
// definition after Def. 8 reads (topology -> primal sheets, Def. 3 -> primal chords, Def. 4 ->
// association, Def. 8 -> MeshOnModel, Defs. 9-10). Used by the generator's checks, its report
// and the CLI (`check` and `sheets`, cli/analysis.hpp, which validate the topology first and
// build it lean).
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

  /// The association computed from the topology (inferred, or on a model). `lean` frees, once
  /// the step that last reads them is done, the arrays that no definition after it reads,
  /// leaving them empty (their counts stay): topo.face_valence before the sheets,
  /// sheets.edge_sheet and sheet_edges after them, chords.face_chord and topo.hex_faces after
  /// the chords (`check`'s memory on millions of hexes).
  template <class Associate>
  MeshAnalysis(const HexMesh& m, Topology t, Associate associate, bool lean = false)
      : mesh(m),
        topo(std::move(t)),
        sheets(sheets_of(mesh, topo, lean)),
        chords(chords_of(mesh, topo, sheets, lean)),
        assoc(associate(topo)),
        on_model(mesh, topo, sheets, chords, assoc) {}

  MeshAnalysis(const MeshAnalysis&) = delete;
  MeshAnalysis& operator=(const MeshAnalysis&) = delete;

 private:
  template <class T>
  static void release(std::vector<T>& v) {
    std::vector<T>().swap(v);
  }
  static Sheets sheets_of(const HexMesh& m, Topology& t, bool lean) {
    if (lean) release(t.face_valence);
    Sheets s = primal_sheets(m, t);
    if (lean) release(s.edge_sheet), s.sheet_edges = Csr{};
    return s;
  }
  static Chords chords_of(const HexMesh& m, Topology& t, const Sheets& s, bool lean) {
    Chords c = primal_chords(m, t, s);
    if (lean) release(c.face_chord), release(t.hex_faces);
    return c;
  }
};

}  // namespace funsheet
