#!/usr/bin/python3
"""The generator's refined meshes of curved parts, measured by scripts/distance (numpy and
Gmsh's OpenCASCADE kernel: no code shared with funsheet's projection, which placed the nodes).

    distance_test.py FUNSHEET_BIN SOURCE_DIR [SHARED_DIR]

1. scripts/distance itself, on a case derived by hand: the unit cube as one hex against the
   model cube [0, 1.1]^3: mesh->model 0.1 (the hex's faces x, y, z = 1 lie 0.1 inside), and
   model->mesh 0.1 sqrt(3) (the model's corner (1.1, 1.1, 1.1) to the hex's corner (1, 1, 1)).
2. The arch (corpus/cad/arch.step, Gmsh OCC) and the arch as Gmsh's tet mesh
   (corpus/cad/arch_tets.vtk), gmds' quarter crown and B45 (a half-elliptic boss against
   a side; tet meshes written by others) and pythonocc's sample part (a STEP part whose
   pocket is a rounded rectangle; refined min scaled Jacobian >= 0.2 too), the last three
   skipped without SHARED_DIR: generate, then the
   distance both ways, against the model the generator read (the CAD part's exact faces; the
   tet mesh's boundary facets). Each must be within the bound measured for it
   (docs/generator.md, "Distance to the model"), and agree with report.json's sampled
   Hausdorff distance within 35 % (the two sample differently). The blocks and the refined
   mesh must be fundamental on the model (`funsheet check --model`).

Exit 77 (CTest: skipped) only when numpy, scipy, meshio or gmsh cannot be imported.
"""
import json
import os
import subprocess
import sys
import tempfile

try:
    import numpy as np  # noqa: F401
    import scipy  # noqa: F401
    import meshio  # noqa: F401
    import gmsh  # noqa: F401
except ImportError as e:  # pragma: no cover - depends on the machine
    print(f"skipped: {sys.executable} lacks {e.name} (scripts/install-deps installs python3-scipy, python3-meshio, python3-gmsh)")
    sys.exit(77)

FUNSHEET, SOURCE = sys.argv[1], sys.argv[2]
SHARED = sys.argv[3] if len(sys.argv) > 3 else os.path.join(SOURCE, "..", "shared")
DISTANCE = os.path.join(SOURCE, "scripts", "distance")
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def distance(mesh, model):
    out = subprocess.run([sys.executable, DISTANCE, mesh, model, "--json"], capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit(f"scripts/distance {mesh} {model} failed: {out.stderr.strip()}")
    return json.loads(out.stdout)


with tempfile.TemporaryDirectory() as tmp:
    # 1. Derived by hand.
    hexfile, model = os.path.join(tmp, "cube.vtk"), os.path.join(tmp, "cube11.off")
    pts = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
    order = [0, 1, 3, 2, 4, 5, 7, 6]  # VTK hex order of the grid corners
    with open(hexfile, "w") as f:
        f.write("# vtk DataFile Version 3.0\ncube\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 double\n")
        for p in pts:
            f.write("%g %g %g\n" % p)
        f.write("CELLS 1 9\n8 " + " ".join(map(str, order)) + "\nCELL_TYPES 1\n12\n")
    with open(model, "w") as f:
        f.write("OFF\n8 6 0\n")
        for p in pts:
            f.write("%g %g %g\n" % tuple(1.1 * c for c in p))
        for q in ([0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]):
            f.write("4 " + " ".join(map(str, q)) + "\n")
    d = distance(hexfile, model)
    check(abs(d["mesh_to_model"] - 0.1) < 1e-9, f"unit hex in [0,1.1]^3: mesh->model {d['mesh_to_model']} = 0.1")
    check(abs(d["model_to_mesh"] - 0.1 * 3 ** 0.5) < 1e-9,
          f"unit hex in [0,1.1]^3: model->mesh {d['model_to_mesh']} = 0.1 sqrt(3)")

    # 2. Curved parts: (model, status, bound on both distances as a fraction of the diagonal).
    cases = [(os.path.join(SOURCE, "corpus/cad/arch.step"), "ok", 1e-3),
             (os.path.join(SOURCE, "corpus/cad/arch_tets.vtk"), "ok", 1.5e-3)]
    for name, bound in (("gmds_mambo_tets/quarter_crown.vtk", 1.5e-3), ("gmds_mambo_tets/B45.vtk", 1.5e-3),
                        ("pythonocc/face_recognition_sample_part.stp", 1e-3)):
        path = os.path.join(SHARED, "external/models", name)
        if os.path.isfile(path):
            cases.append((path, "ok", bound))
        else:
            print(f"skipped: {path} (../shared absent)")
    for model, status, bound in cases:
        name = os.path.basename(model)
        out = os.path.join(tmp, name + ".out")
        run = subprocess.run([FUNSHEET, "generate", model, "-o", out, "--quiet"], capture_output=True, text=True)
        if run.returncode not in (0, 3):
            check(False, f"{name}: generate exit {run.returncode}: {run.stderr.strip()}")
            continue
        rep = json.load(open(os.path.join(out, "report.json")))
        if status:
            check(rep["status"] == status, f"{name}: status {rep['status']} == {status} ({rep['status_reason']})")
        d = distance(os.path.join(out, "mesh.vtk"), model)
        worst = max(d["mesh_to_model_fraction"], d["model_to_mesh_fraction"])
        check(worst <= bound, f"{name}: both distances within {bound} of the diagonal "
              f"(mesh->model {d['mesh_to_model_fraction']:.3g}, model->mesh {d['model_to_mesh_fraction']:.3g})")
        for mesh in ("blocks.vtk", "mesh.vtk"):
            c = subprocess.run([FUNSHEET, "check", os.path.join(out, mesh), "--model", model, "--json"],
                               capture_output=True, text=True)
            fundamental = c.returncode == 0 and json.loads(c.stdout)["fundamental"]
            check(fundamental, f"{name}: {mesh} fundamental on the model")
        if name.endswith(".stp"):  # a pocket's rounded corners: its block nodes in their bends (ops/bends.hpp)
            sj = rep["refined"]["min_scaled_jacobian"]
            check(sj >= 0.2, f"{name}: refined min scaled Jacobian {sj:.3g} >= 0.2")
        h = rep["refined"]["hausdorff"]
        indep = max(d["mesh_to_model"], d["model_to_mesh"])
        check(abs(h - indep) <= 0.35 * indep, f"{name}: report.json's Hausdorff {h:.4g} agrees with {indep:.4g}")

if failures:
    print(f"{len(failures)} checks failed")
    sys.exit(1)
