#!/usr/bin/python3
"""Turns the greedy's trace of `funsheet classify MODEL --trace --json` into one VTK file per
step of the paper's Fig. 15, for render.py: the model's vertices as points (in the order of
their input index), its curves as line cells with cell data `curve_type` (the type after the
step; 0 marks a virtual curve closing an open cycle, drawn only in the last panel).

  /usr/bin/python3 paper_figures/trace_to_vtk.py classify.json OUTDIR PREFIX

writes PREFIX_0.vtk (initial types, Fig. 15a), PREFIX_1.vtk ... PREFIX_n.vtk (after each
step of the trace, Figs. 15b-g) and PREFIX_final.vtk (final types and the virtual curves,
Fig. 15h), and prints the per-step summary. Curves are drawn as straight segments between
their end vertices (the curves of a polyhedral model).
"""
import json
import os
import sys


def die(msg):
    print("trace_to_vtk.py: error: " + msg, file=sys.stderr)
    sys.exit(2)


def write_vtk(path, points, lines, types):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write("# vtk DataFile Version 3.0\nfunsheet classify trace\nASCII\nDATASET UNSTRUCTURED_GRID\n")
        f.write("POINTS %d double\n" % len(points))
        for p in points:
            f.write("%r %r %r\n" % tuple(p))
        f.write("CELLS %d %d\n" % (len(lines), 3 * len(lines)))
        for a, b in lines:
            f.write("2 %d %d\n" % (a, b))
        f.write("CELL_TYPES %d\n" % len(lines))
        f.write("3\n" * len(lines))
        f.write("CELL_DATA %d\nSCALARS curve_type int 1\nLOOKUP_TABLE default\n" % len(lines))
        for t in types:
            f.write("%d\n" % t)
    os.replace(tmp, path)


def main():
    if len(sys.argv) != 4:
        die("usage: trace_to_vtk.py CLASSIFY.json OUTDIR PREFIX")
    src, out, prefix = sys.argv[1:]
    try:
        with open(src) as f:
            j = json.load(f)
    except (OSError, ValueError) as e:
        die("%s: %s" % (src, e))
    if "trace" not in j:
        die("%s: no 'trace' (run funsheet classify with --trace --json and the greedy solver)" % src)
    # Points: the model's vertices, indexed by their input point index.
    index = sorted(v["index"] for v in j["vertices"])
    where = {i: k for k, i in enumerate(index)}
    pos = {v["index"]: v["point"] for v in j["vertices"]}
    points = [pos[i] for i in index]
    curves = j["curves"]
    for c in curves:
        if not c.get("ends") or any(e not in where for e in c["ends"]):
            die("%s: curve %s does not join two model vertices" % (src, c.get("id")))
    lines = [(where[c["ends"][0]], where[c["ends"][1]]) for c in curves]
    key = {frozenset(c["ends"]): k for k, c in enumerate(curves)}
    types = [c["initial_type"] for c in curves]
    os.makedirs(out, exist_ok=True)
    write_vtk(os.path.join(out, "%s_0.vtk" % prefix), points, lines, types)
    summary = [{"step": 0, "types": list(types)}]
    for n, step in enumerate(j["trace"], 1):
        for ch in step["changes"]:
            k = key.get(frozenset(ch["ends"]))
            if k is None:
                die("%s: trace step %d changes an unknown curve %s" % (src, n, ch["ends"]))
            types[k] = ch["to"]
        write_vtk(os.path.join(out, "%s_%d.vtk" % (prefix, n)), points, lines, types)
        summary.append({"step": n, "vertex": step["vertex"], "changes": step["changes"],
                        "type": step.get("type"), "invalid_after": step.get("invalid_after")})
    final = [c["type"] for c in curves]
    if final != types:
        die("%s: replaying the trace does not give the final curve types" % src)
    vlines = [(where[v["ends"][0]], where[v["ends"][1]]) for v in j.get("virtual_curves", [])]
    write_vtk(os.path.join(out, "%s_final.vtk" % prefix), points, lines + vlines, final + [0] * len(vlines))
    print(json.dumps({"steps": summary, "virtual_curves": [v["ends"] for v in j.get("virtual_curves", [])],
                      "cycles": [c["vertices"] for c in j.get("cycles", [])]}, indent=1))


if __name__ == "__main__":
    main()
