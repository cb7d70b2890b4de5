#!/usr/bin/python3
"""Real clients read what funsheet writes, and funsheet reads what they write (issue 13).

    meshio_gmsh_test.py FUNSHEET_BIN SOURCE_DIR

`funsheet generate` writes blocks.* and mesh.* of a corpus model in every format (vtk, msh,
mesh, exo); Debian's meshio reads each, and every format must give the same nodes, the same
hexes, the same boundary quads (checked against the boundary faces of the hexes, computed
here) with the same model surface, and the same block per hex (docs/formats.md). Gmsh (its
Python API) opens mesh.msh and must list one named physical surface per model surface and
one physical volume per block. Then meshio writes the mesh in each format it shares with
funsheet, and `funsheet convert` must read every one back with the same hexes and tags.

Exit 77 (CTest: skipped) only when meshio, netCDF4 or gmsh cannot be imported, with the
reason; scripts/install-deps installs them (python3-meshio, python3-netcdf4, python3-gmsh).
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

MISSING = []
try:
    import numpy as np
    import meshio
except ImportError as e:  # pragma: no cover - depends on the machine
    MISSING.append(f"meshio ({e})")
try:
    import netCDF4
except ImportError as e:  # pragma: no cover
    MISSING.append(f"netCDF4 ({e})")
try:
    import gmsh
except ImportError as e:  # pragma: no cover
    MISSING.append(f"gmsh ({e})")
if MISSING:
    print(f"skipped: {sys.executable} lacks " + ", ".join(MISSING) +
          " (scripts/install-deps installs python3-meshio python3-netcdf4 python3-gmsh)")
    sys.exit(77)

BIN, SRC = sys.argv[1], sys.argv[2]
MODEL = "house"  # 10 surfaces, 24 blocks (paper Fig. 16)
FORMATS = ["vtk", "msh", "mesh", "exo"]
# Local faces of a hex, VTK order (src/mesh/reference_hex.hpp, ref::kFaces).
FACES = [(0, 4, 7, 3), (1, 2, 6, 5), (0, 1, 5, 4), (3, 7, 6, 2), (0, 3, 2, 1), (4, 5, 6, 7)]
# Exodus side k+1 of a HEX8 is this local face (src/io/exodus.cpp).
FACE_OF_EXODUS_SIDE = [2, 1, 3, 0, 4, 5]

passed = failed = 0


def check(cond, what):
    global passed, failed
    if cond:
        passed += 1
    else:
        failed += 1
        print("FAILED: " + what)


def run(*args):
    r = subprocess.run([BIN, *args], capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"funsheet {' '.join(args)} failed ({r.returncode}): {r.stderr}")
    return r


def blocks_of(mesh, name):
    return [(c.type, np.asarray(c.data), i) for i, c in enumerate(mesh.cells) if c.type == name]


def boundary_faces(hexes):
    """Sorted node tuples of the faces in exactly one hex."""
    count = {}
    for h in hexes:
        for f in FACES:
            k = tuple(sorted(int(h[a]) for a in f))
            count[k] = count.get(k, 0) + 1
    return {k for k, n in count.items() if n == 1}


def names_of(var):
    """Exodus name strings (fixed-width, NUL-padded characters)."""
    var.set_auto_mask(False)
    return [b"".join(c).decode().rstrip("\x00") for c in var[:]]


def read_tagged(path, fmt):
    """(points, hexes, quad -> surface, per-hex block) as meshio (and netCDF4 for Exodus side
    sets, which meshio does not read) gives them."""
    m = meshio.read(path)
    hexes = np.concatenate([d for _, d, _ in blocks_of(m, "hexahedron")])
    quads, blocks = {}, []
    if fmt == "vtk":
        for _, d, i in blocks_of(m, "quad"):
            for q, s in zip(d, np.ravel(m.cell_data["surface_tag"][i])):
                quads[tuple(sorted(map(int, q)))] = int(s)
        for _, d, i in blocks_of(m, "hexahedron"):
            blocks += [int(b) for b in np.ravel(m.cell_data["block_id"][i])]
    elif fmt in ("msh", "mesh"):
        key = "gmsh:physical" if fmt == "msh" else "medit:ref"
        for _, d, i in blocks_of(m, "quad"):
            for q, s in zip(d, np.ravel(m.cell_data[key][i])):
                quads[tuple(sorted(map(int, q)))] = int(s) - 1
        for _, d, i in blocks_of(m, "hexahedron"):
            blocks += [int(b) - 1 for b in np.ravel(m.cell_data[key][i])]
        if fmt == "msh":
            names = {(int(v[0]), int(v[1])): k for k, v in m.field_data.items()}  # (tag, dim) -> name
            check(all(names.get((s + 1, 2)) == f"surface_{s}" for s in set(quads.values())), "msh physical surface names")
            check(all(names.get((b + 1, 3)) == f"block_{b}" for b in set(blocks)), "msh physical volume names")
    else:  # exo: element blocks in meshio; side sets and the element map from netCDF4
        with netCDF4.Dataset(path) as nc:
            emap = np.asarray(nc.variables["elem_num_map"][:]) - 1
            names = names_of(nc.variables["eb_names"])
            for k, (_, d, _) in enumerate(blocks_of(m, "hexahedron")):
                blocks += [int(names[k].split("_")[1])] * len(d)
            ss_names = names_of(nc.variables["ss_names"])
            for k, name in enumerate(ss_names):
                elems = np.asarray(nc.variables[f"elem_ss{k + 1}"][:]) - 1
                sides = np.asarray(nc.variables[f"side_ss{k + 1}"][:]) - 1
                for e, s in zip(elems, sides):
                    q = tuple(sorted(int(hexes[e][a]) for a in FACES[FACE_OF_EXODUS_SIDE[s]]))
                    quads[q] = int(name.split("_")[1])
        # In mesh order (the map gives each Exodus element's index in the mesh).
        order = np.argsort(emap)
        hexes, blocks = hexes[order], [blocks[i] for i in order]
    return np.asarray(m.points), hexes, quads, blocks


def main(tmp):
    model = os.path.join(SRC, "corpus", MODEL + ".off")
    out = {}
    for fmt in FORMATS:
        d = os.path.join(tmp, fmt)
        run("generate", model, "-o", d, "--refine", "2", "--format", fmt, "--quiet")
        out[fmt] = d
    report = json.load(open(os.path.join(out["vtk"], "report.json")))
    surfaces = len(json.loads(run("model", model, "--json").stdout)["surfaces"])

    for stem, nblocks in (("blocks", report["blocks"]), ("mesh", report["blocks"])):
        ref = None
        for fmt in FORMATS:
            path = os.path.join(out[fmt], f"{stem}.{fmt}")
            pts, hexes, quads, blocks = read_tagged(path, fmt)
            what = f"{stem}.{fmt}"
            check(len(hexes) == (report["blocks"] if stem == "blocks" else report["refined"]["hexes"]),
                  f"{what}: hex count")
            check(set(quads) == boundary_faces(hexes), f"{what}: the quads are the boundary faces of the hexes")
            check(sorted(set(quads.values())) == list(range(surfaces)), f"{what}: one tag per model surface")
            check(sorted(set(blocks)) == list(range(nblocks)), f"{what}: block ids 0..{nblocks - 1}")
            if stem == "blocks":
                check(blocks == list(range(nblocks)), f"{what}: block i is hex i")
            if ref is None:
                ref = (pts, hexes, quads, blocks)
            else:
                check(np.array_equal(pts, ref[0]), f"{what}: same nodes as {stem}.vtk")
                check(np.array_equal(hexes, ref[1]), f"{what}: same hexes as {stem}.vtk")
                check(quads == ref[2], f"{what}: same quads and surfaces as {stem}.vtk")
                check(blocks == ref[3], f"{what}: same blocks as {stem}.vtk")
        if stem == "mesh":
            check(all(np.bincount(ref[3]) == 8), "mesh: refine 2 puts 8 hexes in every block")
        mesh_ref = ref

    # Exodus: node sets per model curve and vertex, as meshio reads them.
    m = meshio.read(os.path.join(out["exo"], "mesh.exo"))
    curves = [k for k in m.point_sets if k.startswith("curve_")]
    vertices = [k for k in m.point_sets if k.startswith("vertex_")]
    mj = json.loads(run("model", model, "--json").stdout)
    check(len(curves) == len(mj["curves"]), f"mesh.exo: one node set per curve ({len(curves)})")
    check(len(vertices) == len(mj["vertices"]), f"mesh.exo: one node set per vertex ({len(vertices)})")
    check(all(len(m.point_sets[v]) == 1 for v in vertices), "mesh.exo: a vertex node set holds one node")

    # Gmsh: physical groups of mesh.msh, and it reads every format it knows.
    gmsh.initialize(["-noenv"])
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(os.path.join(out["msh"], "mesh.msh"))
    groups = gmsh.model.getPhysicalGroups()
    psurf = sorted(gmsh.model.getPhysicalName(d, t) for d, t in groups if d == 2)
    pvol = [t for d, t in groups if d == 3]
    check(psurf == sorted(f"surface_{s}" for s in range(surfaces)), f"gmsh: one named physical surface per model surface: {psurf}")
    check(len(pvol) == report["blocks"], "gmsh: one physical volume per block")
    gmsh.finalize()
    for fmt in ("msh", "vtk", "mesh"):
        gmsh.initialize(["-noenv"])
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.open(os.path.join(out[fmt], f"mesh.{fmt}"))
        types, tags, _ = gmsh.model.mesh.getElements()
        count = {int(t): len(g) for t, g in zip(types, tags)}
        check(count.get(5) == report["refined"]["hexes"], f"gmsh mesh.{fmt}: hexes {count.get(5)}")
        check(count.get(3) == len(mesh_ref[2]), f"gmsh mesh.{fmt}: boundary quads {count.get(3)}")
        gmsh.finalize()

    # funsheet reads what meshio writes: each format, back to VTK by `funsheet convert`.
    src = meshio.read(os.path.join(out["vtk"], "mesh.vtk"))
    hexd = [c for c in src.cells if c.type == "hexahedron"][0].data
    quadd = [c for c in src.cells if c.type == "quad"][0].data
    stags = np.ravel([d for c, d in zip(src.cells, src.cell_data["surface_tag"]) if c.type == "quad"][0])
    btags = np.ravel([d for c, d in zip(src.cells, src.cell_data["block_id"]) if c.type == "hexahedron"][0])
    # One cell block per surface and per block, as meshio itself reads Gmsh files (its MSH 4.1
    # writer takes one entity per cell block).
    surf_ids, block_ids = sorted(set(map(int, stags))), sorted(set(map(int, btags)))
    cells = [("quad", quadd[stags == t]) for t in surf_ids] + [("hexahedron", hexd[btags == b]) for b in block_ids]
    per_block = [np.full(int((stags == t).sum()), t) for t in surf_ids] + \
                [np.full(int((btags == b).sum()), -1) for b in block_ids]
    block_per = [np.full(int((stags == t).sum()), -1) for t in surf_ids] + \
                [np.full(int((btags == b).sum()), b) for b in block_ids]
    tag1 = [np.full(int((stags == t).sum()), t + 1) for t in surf_ids] + \
           [np.full(int((btags == b).sum()), b + 1) for b in block_ids]
    gmsh_data = dict(cell_data={"gmsh:physical": tag1, "gmsh:geometrical": tag1})
    written = {
        # meshio's own conventions per format; funsheet's readers take them as documented.
        "meshio.vtk": ("vtk", dict(cell_data={"surface_tag": per_block, "block_id": block_per}), True),
        # meshio's MSH 4.1 writer also needs each node's entity
        "meshio41.msh": ("gmsh", dict(gmsh_data, point_data={"gmsh:dim_tags": np.tile([3, 1], (len(src.points), 1))}),
                         True),
        "meshio22.msh": ("gmsh22", gmsh_data, True),
        "meshio.mesh": ("medit", dict(cell_data={"medit:ref": tag1}), True),
        "meshio.exo": ("exodus", dict(), False),  # meshio writes no side sets
    }
    for name, (fmt, extra, tagged) in written.items():
        path = os.path.join(tmp, name)
        mm = meshio.Mesh(src.points, cells if tagged else [("hexahedron", hexd)], **extra)
        kwargs = {"binary": False} if fmt in ("vtk", "gmsh", "gmsh22") else {}
        meshio.write(path, mm, file_format=fmt, **kwargs)
        back = os.path.join(tmp, name + ".back.vtk")
        r = run("convert", path, "-o", back)
        check(f"{len(hexd)} hexahedra" in r.stderr, f"funsheet reads {name}: {r.stderr.strip()}")
        if tagged:
            check(f"{len(quadd)} tagged boundary quads" in r.stderr, f"funsheet reads the quads of {name}")
            _, hexes, quads, blocks = read_tagged(back, "vtk")
            check(np.array_equal(hexes, hexd), f"{name}: same hexes after funsheet")
            check(quads == mesh_ref[2], f"{name}: same quads and surfaces after funsheet")
            check(blocks == list(map(int, btags)), f"{name}: same blocks after funsheet")
        else:
            check(np.array_equal(meshio.read(back).cells[0].data, hexd), f"{name}: same hexes after funsheet")
        # `check` and `info` take the file too.
        run("info", path)

    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    TMP = tempfile.mkdtemp(prefix="funsheet-clients-")
    try:
        sys.exit(main(TMP))
    finally:
        shutil.rmtree(TMP, ignore_errors=True)
