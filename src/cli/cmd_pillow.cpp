// funsheet pillow MESH (--faces FILE | --boundary | --surface ID...) [--side 0|1] -o OUT:
// pillowing / sheet insertion (Mitchell & Tautges 1995; paper Sect. 3 step 4).
//
// The quad set F: --boundary = every boundary quad; --surface ID... = every face whose label
// is one of the IDs (boundary surfaces and/or cut labels >= 1000000); --faces FILE = the
// quads listed in FILE. Faces file format: one quad per line, "a b c d" (its 4 node ids,
// 0-based in file order, in any rotation or direction), optionally a 5th number "h": the hex
// on the chosen side of that quad (it must have the quad). '#' starts a comment; blank lines
// are ignored. The side: a boundary quad's hex; else, per connected part of F, the side of
// the given hex h if a quad of the part has one, else side --side (0: the lower-numbered
// hex at the part's first face in the topology's face order, 1: the other) propagated across
// F. A refused pillow prints its reason (one line), writes nothing and exits with code 1.
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/command.hpp"
#include "cli/labelled_mesh.hpp"
#include "dual/sheets.hpp"
#include "mesh/topology.hpp"
#include "ops/pillow.hpp"

namespace {
struct PillowArgs {
  std::string in, out, faces;
  bool boundary = false;
  std::vector<int> surfaces;
  int side = 0;
  double fraction = 0.3, feature_angle = 30.0;
  bool json = false, binary = false;
};

using namespace funsheet;

/// Reads a faces file: face ids of the mesh, and seeds for those with a hex given.
void read_faces_file(const std::string& path, const HexMesh& m, const Topology& t,
                     std::vector<Index>& faces, std::vector<HexFace>& seeds) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open the faces file");
  std::map<std::array<Index, 4>, Index> by_nodes;
  for (Index f = 0; f < t.num_faces(); ++f) {
    auto k = t.faces[f];
    std::sort(k.begin(), k.end());
    by_nodes[k] = f;
  }
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (auto c = line.find('#'); c != std::string::npos) line.resize(c);
    std::istringstream ls(line);
    std::vector<long long> v;
    std::string tok;
    while (ls >> tok) {
      try {
        size_t used = 0;
        long long x = std::stoll(tok, &used);
        if (used != tok.size()) throw std::invalid_argument(tok);
        v.push_back(x);
      } catch (const std::exception&) {
        throw Error(path + ":" + std::to_string(lineno) + ": '" + tok + "' is not an integer");
      }
    }
    if (v.empty()) continue;
    if (v.size() != 4 && v.size() != 5)
      throw Error(path + ":" + std::to_string(lineno) + ": expected 4 node ids (and optionally a hex id), got " +
                  std::to_string(v.size()) + " numbers");
    std::array<Index, 4> k;
    for (int i = 0; i < 4; ++i) {
      if (v[i] < 0 || v[i] >= m.num_nodes())
        throw Error(path + ":" + std::to_string(lineno) + ": node " + std::to_string(v[i]) +
                    " does not exist (the mesh has " + std::to_string(m.num_nodes()) + " nodes)");
      k[i] = static_cast<Index>(v[i]);
    }
    std::sort(k.begin(), k.end());
    auto it = by_nodes.find(k);
    if (it == by_nodes.end())
      throw Error(path + ":" + std::to_string(lineno) + ": no face of the mesh has nodes " +
                  std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + " " +
                  std::to_string(v[3]));
    faces.push_back(it->second);
    if (v.size() == 5) {
      Index h = v[4] >= 0 && v[4] < m.num_hexes() ? static_cast<Index>(v[4]) : kNone;
      int lf = h == kNone ? -1 : t.local_face(h, it->second);
      if (lf < 0)
        throw Error(path + ":" + std::to_string(lineno) + ": hex " + std::to_string(v[4]) +
                    " does not have this quad");
      seeds.push_back({h, lf});
    }
  }
  if (faces.empty()) throw Error(path + ": the faces file lists no quad");
}

funsheet::cli::Command reg{
    "pillow", "Insert a sheet along a quad set (pillowing)", [](CLI::App& app) {
      auto a = std::make_shared<PillowArgs>();
      app.add_option("MESH", a->in, "hex mesh (.vtk with face_label_0..5, or tagged boundary quads in .vtk, .msh, .mesh, .exo)")->required();
      auto* faces = app.add_option("--faces", a->faces, "faces file (lines 'a b c d [hex]')");
      auto* boundary = app.add_flag("--boundary", a->boundary, "pillow the whole boundary");
      auto* surface = app.add_option("--surface", a->surfaces, "labels whose faces form the set");
      faces->excludes(boundary)->excludes(surface);
      boundary->excludes(surface);
      app.add_option("--side", a->side, "0 or 1: side of interior parts without a given hex")
          ->check(CLI::Range(0, 1));
      app.add_option("--fraction", a->fraction, "twin offset, fraction of the edge length (0.3)")
          ->check(CLI::Range(0.0, 1.0));
      app.add_option("--feature-angle", a->feature_angle,
                     "degrees, for surfaces when MESH has no face_label_0..5 arrays (default 30)");
      app.add_option("-o,--output", a->out, "output hex mesh")->required();
      app.add_flag("--binary", a->binary, "write binary VTK");
      app.add_flag("--json", a->json, "print a JSON result on stdout");
      app.callback([a] {
        if (a->faces.empty() && !a->boundary && a->surfaces.empty())
          throw Error("pillow: give the quad set: --faces FILE, --boundary or --surface ID");
        io::format_from_path(a->out);
        cli::LabelledMesh m = cli::read_labelled_mesh(a->in, a->feature_angle);
        const Index hexes_before = m.mesh.num_hexes();
        Topology t = build_topology(m.mesh);
        const Index sheets_before = primal_sheets(m.mesh, t).count();
        std::vector<HexFace> F;
        if (a->boundary) {
          F = boundary_quads(m.mesh, t);
        } else {
          std::vector<Index> ids;
          std::vector<HexFace> seeds;
          if (!a->faces.empty())
            read_faces_file(a->faces, m.mesh, t, ids, seeds);
          else
            ids = labelled_faces(m.mesh, t, m.labels, a->surfaces);
          if (ids.empty())
            throw Error(a->in + ": no face carries the label(s) given with --surface");
          F = orient_faces(m.mesh, t, ids, a->side, seeds);
        }
        PillowOptions opt;
        opt.fraction = a->fraction;
        auto t0 = std::chrono::steady_clock::now();
        PillowResult r = pillow(m.mesh, m.labels, F, opt);
        double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        Index sheets_after = sheets_before;
        if (r.ok()) {
          Topology t2 = build_topology(m.mesh);
          sheets_after = primal_sheets(m.mesh, t2).count();
          cli::write_labelled_mesh(a->out, m.mesh, m.labels, {}, a->binary);
        }
        nlohmann::json j;
        if (a->json)
          j = nlohmann::json{{"input", a->in},
                             {"quads", F.size()},
                             {"pillowed", r.ok()},
                             {"refusal", to_string(r.refusal)},
                             {"message", r.message},
                             {"hexes_before", hexes_before},
                             {"hexes_after", m.mesh.num_hexes()},
                             {"sheets_before", sheets_before},
                             {"sheets_after", sheets_after},
                             {"labels_from_file", m.labels_from_file},
                             {"pillow_seconds", seconds}};
        cli::finish_operation(a->json ? &j : nullptr, r.ok(), a->in, a->out, r.message);
        if (!a->json)
          std::cerr << a->out << ": pillowed " << F.size() << " quads, " << m.mesh.num_hexes()
                    << " hexahedra, " << sheets_after << " sheets\n";
      });
    }};
}  // namespace
