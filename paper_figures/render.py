#!/usr/bin/python3
"""Renders the paper's figures from the VTK files funsheet writes (paper_figures/README.md).

Run with Debian's VTK, headless:
  xvfb-run -a -s "-screen 0 1280x1024x24" /usr/bin/python3 paper_figures/render.py \
      --spec paper_figures/figures.json --data DIR --out DIR [--only fig1,fig2]

The spec (JSON) lists figures; a figure is a grid of panels of a fixed pixel size; a panel
draws layers read from one VTK file in DIR:
  cells        every cell of the file (any type, e.g. tets), shrunk, one colour
  hexes        selected hexes, shrunk (the paper's "shrinking parameter"), coloured by the
               sheet they lie in (categorical palette, in the order the sheets are selected)
               or by one colour; optionally faint (opacity) for context
  wireframe    the edges of the selected hexes, unshrunk
  dual_sheets  the dual surface of each selected sheet: in every hex of the sheet, the quad
               through the midpoints of its 4 edges of the sheet's edge group (Def. 3)
  sheet_edges  the edges of each selected sheet, as tubes (Fig. 1)
  dual_chords  the dual curve of each selected chord: face centre to opposite face centre
  sheet_traces where each selected sheet meets one given sheet (2D dual curves of a swept
               cross-section, Figs. 5 and 13)
  lines        line cells of a file (model curves), coloured by a cell array (Fig. 15)
  label        a text at a 3D point
  point_labels names of the file's points, in point order
A layer with "overlay": true is drawn over the others (for traces inside flat hexes).
Sheets and chords are selected by what the file says, never by hand-made geometry:
  {"id": n}                        sheet/chord id as funsheet numbered it
  {"at": [x,y,z], "normal": [..]}  the sheet through the hex nearest to `at` whose edge
                                   group is most parallel to `normal` (the layer orthogonal
                                   to it); with "expect_level": L, fail unless funsheet
                                   wrote that sheet as level L (cell data level_g)
  {"level": L}                     every sheet funsheet found to be of level L
  {"at": [x,y,z], "dir": [..]}     the chord through that hex along `dir`
  {"field": name, "value": v}      every sheet g of a hex whose cell field name_g (or name)
                                   equals v (e.g. sheet levels)
  {"self_intersecting": true}      sheets through a hex with sheet_multiplicity > 1
  {"all": true}                    every sheet
Hex selections: "all", {"sheets": [...]}, {"chords": [...]}, {"not_sheets": [...]},
{"field": name, "value": v}.
"""
import argparse
import json
import math
import os
import sys

import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (registers the OpenGL backend)
import vtkmodules.vtkRenderingFreeType  # noqa: F401  (text)
import vtkmodules.vtkInteractionStyle  # noqa: F401
from vtkmodules.vtkCommonCore import vtkPoints, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import (VTK_HEXAHEDRON, vtkCellArray, vtkPolyData,
                                           vtkUnstructuredGrid)
from vtkmodules.vtkFiltersCore import vtkTubeFilter
from vtkmodules.vtkFiltersGeneral import vtkShrinkFilter
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOLegacy import vtkUnstructuredGridReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkBillboardTextActor3D,
                                         vtkDataSetMapper, vtkPolyDataMapper,
                                         vtkRenderer, vtkRenderWindow, vtkTextActor,
                                         vtkWindowToImageFilter)

# VTK's hexahedron (mesh/reference_hex.hpp): local edge 4g+k is in parallel group g.
HEX_EDGES = [(0, 1), (3, 2), (4, 5), (7, 6), (0, 3), (1, 2), (4, 7), (5, 6),
             (0, 4), (1, 5), (2, 6), (3, 7)]
# Local faces; faces 2a and 2a+1 are opposite, orthogonal to axis a.
HEX_FACES = [(0, 4, 7, 3), (1, 2, 6, 5), (0, 1, 5, 4), (3, 7, 6, 2), (0, 3, 2, 1), (4, 5, 6, 7)]
# The dual quad of group g: its 4 edges (4g+k) in the cyclic order of their midpoints.
DUAL_QUAD_ORDER = [[0, 1, 3, 2], [0, 1, 3, 2], [0, 1, 2, 3]]

# Categorical palette close to the paper's colour figures: green, yellow, red, blue, grey...
PALETTE = [(0.20, 0.70, 0.25), (0.98, 0.85, 0.15), (0.88, 0.15, 0.12), (0.15, 0.40, 0.90),
           (0.55, 0.55, 0.55), (0.95, 0.55, 0.10), (0.60, 0.30, 0.75), (0.10, 0.75, 0.80),
           (0.75, 0.45, 0.30), (0.90, 0.45, 0.70)]
CONTEXT = (0.80, 0.80, 0.80)
NAMED = {"green": PALETTE[0], "yellow": PALETTE[1], "red": PALETTE[2], "blue": PALETTE[3],
         "grey": PALETTE[4], "orange": PALETTE[5], "purple": PALETTE[6], "cyan": PALETTE[7],
         "black": (0.0, 0.0, 0.0), "white": (1.0, 1.0, 1.0), "light": CONTEXT}


def colour(c):
    """A colour given as a name or [r, g, b]."""
    if isinstance(c, str):
        if c not in NAMED:
            die("unknown colour '%s' (known: %s)" % (c, ", ".join(NAMED)))
        return NAMED[c]
    return tuple(c)


def class_colour(layer, k):
    """Colour of the k-th selected sheet/chord: the layer's "colors" list, else the palette."""
    cs = layer.get("colors")
    if cs and k < len(cs):
        return colour(cs[k])
    return PALETTE[(k + layer.get("palette_offset", 0)) % len(PALETTE)]


def die(msg):
    print("render.py: error: " + msg, file=sys.stderr)
    sys.exit(2)


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def unit(a):
    n = math.sqrt(dot(a, a))
    return (a[0] / n, a[1] / n, a[2] / n) if n > 0 else a


def mean(pts):
    n = float(len(pts))
    return (sum(p[0] for p in pts) / n, sum(p[1] for p in pts) / n, sum(p[2] for p in pts) / n)


class Mesh:
    """A legacy VTK unstructured grid as funsheet writes it: hexes, line cells, cell data."""

    def __init__(self, path):
        if not os.path.isfile(path):
            die(path + ": no such file")
        r = vtkUnstructuredGridReader()
        r.SetFileName(path)
        r.ReadAllScalarsOn()
        r.ReadAllFieldsOn()
        r.Update()
        g = r.GetOutput()
        if g is None or g.GetNumberOfPoints() == 0:
            die(path + ": not a VTK unstructured grid with points")
        self.path = path
        self.points = [g.GetPoint(i) for i in range(g.GetNumberOfPoints())]
        self.hexes, self.hex_cell, self.lines, self.line_cell = [], [], [], []
        for c in range(g.GetNumberOfCells()):
            cell = g.GetCell(c)
            ids = [cell.GetPointId(k) for k in range(cell.GetNumberOfPoints())]
            t = g.GetCellType(c)
            if t == VTK_HEXAHEDRON:
                self.hexes.append(ids)
                self.hex_cell.append(c)
            elif t in (3, 4):  # VTK_LINE, VTK_POLY_LINE
                self.lines.append(ids)
                self.line_cell.append(c)
        cd = g.GetCellData()
        self.cell = {}
        for a in range(cd.GetNumberOfArrays()):
            arr = cd.GetArray(a)
            if arr is None:
                continue
            self.cell[arr.GetName()] = [arr.GetComponent(i, 0) for i in range(arr.GetNumberOfTuples())]
        self.bounds = g.GetBounds()

    def field(self, name, h):
        """Cell field `name` at hex h (hex index, not cell index). `sheet_0` falls back to
        `sheet0` (the stage files of funsheet generate --steps)."""
        if name not in self.cell and name.replace("_", "") in self.cell:
            name = name.replace("_", "")
        if name not in self.cell:
            die("%s: no cell field '%s' (has: %s)" % (self.path, name, ", ".join(sorted(self.cell))))
        return int(round(self.cell[name][self.hex_cell[h]]))

    def line_field(self, name, l):
        if name not in self.cell:
            die("%s: no cell field '%s'" % (self.path, name))
        return int(round(self.cell[name][self.line_cell[l]]))

    def hex_points(self, h):
        return [self.points[i] for i in self.hexes[h]]

    def centroid(self, h):
        return mean(self.hex_points(h))

    def group_dir(self, h, g):
        p = self.hex_points(h)
        d = [sub(p[b], p[a]) for a, b in HEX_EDGES[4 * g:4 * g + 4]]
        return unit(mean(d))

    def face_centre(self, h, f):
        p = self.hex_points(h)
        return mean([p[k] for k in HEX_FACES[f]])

    def axis_dir(self, h, a):
        return unit(sub(self.face_centre(h, 2 * a + 1), self.face_centre(h, 2 * a)))

    def nearest_hex(self, at):
        best, bh = None, -1
        for h in range(len(self.hexes)):
            c = self.centroid(h)
            d = dot(sub(c, at), sub(c, at))
            if best is None or d < best:
                best, bh = d, h
        return bh

    def hex_sheets(self, h):
        return [self.field("sheet_%d" % g, h) for g in range(3)]

    def hex_chords(self, h):
        return [self.field("chord_%d" % g, h) for g in range(3)]


def select_sheets(m, sel):
    """Sheet ids, in selection order (that order picks the colours)."""
    out = []

    def add(s):
        if s not in out:
            out.append(s)

    for item in sel:
        if "id" in item:
            add(int(item["id"]))
        elif "at" in item and "normal" in item:
            h = m.nearest_hex(item["at"])
            n = unit(item["normal"])
            g = max(range(3), key=lambda g: abs(dot(m.group_dir(h, g), n)))
            if "expect_level" in item:  # the figure's claim, checked against funsheet's levels
                mask = m.field("level_%d" % g, h)
                if not mask & (1 << (int(item["expect_level"]) - 1)):
                    die("%s: the sheet at %s along %s is not level %s (level mask %d)" % (
                        m.path, item["at"], item["normal"], item["expect_level"], mask))
            add(m.field("sheet_%d" % g, h))
        elif "level" in item:  # every sheet with that level (bit mask level_g, Defs. 11-13)
            bit = 1 << (int(item["level"]) - 1)
            for h in range(len(m.hexes)):
                for g in range(3):
                    if m.field("level_%d" % g, h) & bit:
                        add(m.field("sheet_%d" % g, h))
        elif "field" in item:
            name, v = item["field"], item["value"]
            found = False
            for h in range(len(m.hexes)):
                for g in range(3):
                    key = next((k for k in ("%s_%d" % (name, g), "%s%d" % (name, g)) if k in m.cell), name)
                    if m.field(key, h) == v:
                        found = True
                        if "expect_level" in item:  # the figure's claim, checked
                            mask = m.field("level_%d" % g, h)
                            if not mask & (1 << (int(item["expect_level"]) - 1)):
                                die("%s: the sheet with %s = %s is not level %s (level mask %d)" % (
                                    m.path, name, v, item["expect_level"], mask))
                        add(m.field("sheet_%d" % g, h))
            if not found:
                die("%s: no sheet with %s = %s" % (m.path, name, v))
        elif item.get("all"):
            for h in range(len(m.hexes)):
                for x in m.hex_sheets(h):
                    add(x)
        elif item.get("self_intersecting"):
            for h in range(len(m.hexes)):
                if m.field("sheet_multiplicity", h) > 1:
                    s = m.hex_sheets(h)
                    for g in range(3):
                        if s.count(s[g]) > 1:
                            add(s[g])
        else:
            die("bad sheet selector %s" % json.dumps(item))
    return out


def select_chords(m, sel):
    out = []
    for item in sel:
        if "id" in item:
            c = int(item["id"])
        elif "at" in item and "dir" in item:
            h = m.nearest_hex(item["at"])
            d = unit(item["dir"])
            a = max(range(3), key=lambda a: abs(dot(m.axis_dir(h, a), d)))
            c = m.field("chord_%d" % a, h)
        else:
            die("bad chord selector %s" % json.dumps(item))
        if c not in out:
            out.append(c)
    return out


def select_hexes(m, sel):
    """(hex ids, per hex the index of the selected sheet/chord it lies in, or -1)."""
    n = len(m.hexes)
    if sel in (None, "all"):
        return list(range(n)), [-1] * n
    if "sheets" in sel or "not_sheets" in sel:
        ids = select_sheets(m, sel.get("sheets", sel.get("not_sheets")))
        hs, cls = [], []
        for h in range(n):
            s = m.hex_sheets(h)
            k = next((i for i, x in enumerate(ids) if x in s), -1)
            if (k >= 0) == ("sheets" in sel):
                hs.append(h)
                cls.append(k)
        return hs, cls
    if "in_all_sheets" in sel:
        ids = select_sheets(m, sel["in_all_sheets"])
        hs = [h for h in range(n) if all(x in m.hex_sheets(h) for x in ids)]
        return hs, [-1] * len(hs)
    if "chords" in sel:
        ids = select_chords(m, sel["chords"])
        hs, cls = [], []
        for h in range(n):
            c = m.hex_chords(h)
            k = next((i for i, x in enumerate(ids) if x in c), -1)
            if k >= 0:
                hs.append(h)
                cls.append(k)
        return hs, cls
    if "field" in sel:
        hs = [h for h in range(n) if m.field(sel["field"], h) == sel["value"]]
        return hs, [-1] * len(hs)
    die("bad hex selector %s" % json.dumps(sel))


def colour_of(k, layer):
    if k >= 0 and layer.get("color", "sheets") == "sheets":
        return class_colour(layer, k)
    c = layer.get("color", CONTEXT)
    return CONTEXT if c == "sheets" else colour(c)


def rgb_array(n_comp=3):
    a = vtkUnsignedCharArray()
    a.SetNumberOfComponents(n_comp)
    a.SetName("rgb")
    return a


def add_rgb(arr, c):
    arr.InsertNextTuple3(int(255 * c[0]), int(255 * c[1]), int(255 * c[2]))


def layer_hexes(m, layer):
    hs, cls = select_hexes(m, layer.get("select", "all"))
    g = vtkUnstructuredGrid()
    pts = vtkPoints()
    for p in m.points:
        pts.InsertNextPoint(p)
    g.SetPoints(pts)
    cols = rgb_array()
    for h, k in zip(hs, cls):
        g.InsertNextCell(VTK_HEXAHEDRON, 8, m.hexes[h])
        add_rgb(cols, colour_of(k, layer))
    g.GetCellData().SetScalars(cols)
    shrink = vtkShrinkFilter()
    shrink.SetInputData(g)
    shrink.SetShrinkFactor(layer.get("shrink", 0.8))
    surf = vtkDataSetSurfaceFilter()
    surf.SetInputConnection(shrink.GetOutputPort())
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(surf.GetOutputPort())
    mapper.SetScalarModeToUseCellData()
    mapper.SetColorModeToDirectScalars()
    actor = vtkActor()
    actor.SetMapper(mapper)
    prop = actor.GetProperty()
    prop.SetOpacity(layer.get("opacity", 1.0))
    if layer.get("edges", True):
        prop.EdgeVisibilityOn()
        prop.SetEdgeColor(0.15, 0.15, 0.15)
        prop.SetLineWidth(layer.get("line_width", 1.0))
    prop.SetAmbient(0.25)
    prop.SetDiffuse(0.75)
    return [actor]


def layer_cells(m, layer):
    """Every cell of the file (hexes, tets...) shrunk, in one colour (e.g. Fig. 9a's tets)."""
    r = vtkUnstructuredGridReader()
    r.SetFileName(m.path)
    shrink = vtkShrinkFilter()
    shrink.SetInputConnection(r.GetOutputPort())
    shrink.SetShrinkFactor(layer.get("shrink", 0.8))
    surf = vtkDataSetSurfaceFilter()
    surf.SetInputConnection(shrink.GetOutputPort())
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(surf.GetOutputPort())
    mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    prop = actor.GetProperty()
    prop.SetColor(*colour(layer.get("color", (0.75, 0.82, 0.95))))
    prop.SetOpacity(layer.get("opacity", 1.0))
    if layer.get("edges", True):
        prop.EdgeVisibilityOn()
        prop.SetEdgeColor(0.15, 0.15, 0.15)
    return [actor]


def lines_actor(polys_pts, colours, radius, opacity=1.0):
    """Tubes along segments [(p, q)], each with its colour."""
    pd = vtkPolyData()
    pts = vtkPoints()
    lines = vtkCellArray()
    cols = rgb_array()
    for (p, q), c in zip(polys_pts, colours):
        i = pts.InsertNextPoint(p)
        j = pts.InsertNextPoint(q)
        lines.InsertNextCell(2)
        lines.InsertCellPoint(i)
        lines.InsertCellPoint(j)
        add_rgb(cols, c)
    pd.SetPoints(pts)
    pd.SetLines(lines)
    pd.GetCellData().SetScalars(cols)
    tube = vtkTubeFilter()
    tube.SetInputData(pd)
    tube.SetRadius(radius)
    tube.SetNumberOfSides(16)
    tube.CappingOn()
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(tube.GetOutputPort())
    mapper.SetScalarModeToUseCellData()
    mapper.SetColorModeToDirectScalars()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetOpacity(opacity)
    return actor


def diag(m):
    b = m.bounds
    return math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2)


def layer_wireframe(m, layer):
    hs, _ = select_hexes(m, layer.get("select", "all"))
    seen, segs = set(), []
    for h in hs:
        for a, b in HEX_EDGES:
            i, j = m.hexes[h][a], m.hexes[h][b]
            key = (min(i, j), max(i, j))
            if key not in seen:
                seen.add(key)
                segs.append((m.points[i], m.points[j]))
    c = colour(layer.get("color", (0.3, 0.3, 0.3)))
    r = layer.get("radius", 0.0025) * diag(m)
    return [lines_actor(segs, [c] * len(segs), r, layer.get("opacity", 1.0))]


def layer_dual_sheets(m, layer):
    ids = select_sheets(m, layer["sheets"])
    pd = vtkPolyData()
    pts = vtkPoints()
    polys = vtkCellArray()
    cols = rgb_array()
    for h in range(len(m.hexes)):
        s = m.hex_sheets(h)
        p = m.hex_points(h)
        for g in range(3):
            if s[g] not in ids:
                continue
            edges = HEX_EDGES[4 * g:4 * g + 4]
            polys.InsertNextCell(4)
            for k in DUAL_QUAD_ORDER[g]:
                a, b = edges[k]
                polys.InsertCellPoint(pts.InsertNextPoint(mean([p[a], p[b]])))
            add_rgb(cols, class_colour(layer, ids.index(s[g])))
    pd.SetPoints(pts)
    pd.SetPolys(polys)
    pd.GetCellData().SetScalars(cols)
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(pd)
    mapper.SetScalarModeToUseCellData()
    mapper.SetColorModeToDirectScalars()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetOpacity(layer.get("opacity", 0.9))
    actor.GetProperty().SetAmbient(0.3)
    actor.GetProperty().BackfaceCullingOff()
    return [actor]


def layer_sheet_edges(m, layer):
    ids = select_sheets(m, layer["sheets"])
    seen, segs, cols = set(), [], []
    for h in range(len(m.hexes)):
        s = m.hex_sheets(h)
        for g in range(3):
            if s[g] not in ids:
                continue
            for a, b in HEX_EDGES[4 * g:4 * g + 4]:
                i, j = m.hexes[h][a], m.hexes[h][b]
                key = (min(i, j), max(i, j))
                if key not in seen:
                    seen.add(key)
                    segs.append((m.points[i], m.points[j]))
                    cols.append(class_colour(layer, ids.index(s[g])))
    r = layer.get("radius", 0.012) * diag(m)
    return [lines_actor(segs, cols, r)]


def layer_dual_chords(m, layer):
    ids = select_chords(m, layer["chords"])
    segs, cols = [], []
    for h in range(len(m.hexes)):
        c = m.hex_chords(h)
        for a in range(3):
            if c[a] in ids:
                segs.append((m.face_centre(h, 2 * a), m.face_centre(h, 2 * a + 1)))
                cols.append(class_colour(layer, ids.index(c[a])))
    r = layer.get("radius", 0.01) * diag(m)
    return [lines_actor(segs, cols, r)]


def layer_sheet_traces(m, layer):
    """The chords where each selected sheet meets the sheet `in_sheet` (e.g. the one layer
    of a swept cross-section): the 2D dual curves of Figs. 5 and 13. A chord along axis a of a
    hex lies in the sheets of the two other edge groups (Def. 4)."""
    ids = select_sheets(m, layer["sheets"])
    plane = select_sheets(m, layer["in_sheet"])
    segs, cols = [], []
    for h in range(len(m.hexes)):
        s = m.hex_sheets(h)
        for a in range(3):
            others = [s[g] for g in range(3) if g != a]
            for k, x in enumerate(ids):
                rest = list(others)
                if x in rest:
                    rest.remove(x)
                    if rest[0] in plane:
                        segs.append((m.face_centre(h, 2 * a), m.face_centre(h, 2 * a + 1)))
                        cols.append(class_colour(layer, k))
                        break
    r = layer.get("radius", 0.012) * diag(m)
    return [lines_actor(segs, cols, r)]


def layer_lines(m, layer):
    """Line cells of the file (e.g. model curves), coloured by a cell field."""
    name = layer.get("color_by")
    cmap = layer.get("colors", {})
    segs, cols = [], []
    for l, ids in enumerate(m.lines):
        c = colour(layer.get("color", (0, 0, 0)))
        if name:
            v = str(m.line_field(name, l))
            c = colour(cmap.get(v, c))
        for k in range(len(ids) - 1):
            segs.append((m.points[ids[k]], m.points[ids[k + 1]]))
            cols.append(c)
    r = layer.get("radius", 0.008) * diag(m)
    return [lines_actor(segs, cols, r)]


def layer_label(m, layer):
    a = vtkBillboardTextActor3D()
    a.SetInput(layer["text"])
    a.SetPosition(*layer["at"])
    tp = a.GetTextProperty()
    tp.SetFontSize(layer.get("size", 20))
    tp.SetColor(*colour(layer.get("color", (0, 0, 0))))
    tp.BoldOn()
    tp.SetJustificationToCentered()
    tp.SetVerticalJustificationToCentered()
    return [a]


def layer_point_labels(m, layer):
    """Names of the file's points, in point order (e.g. the model vertices a..i of Fig. 15),
    pushed away from the centre by `offset` (a fraction of the diagonal)."""
    b = m.bounds
    centre = ((b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2)
    off = layer.get("offset", 0.06) * diag(m)
    out = []
    for i, name in enumerate(layer["names"]):
        if i >= len(m.points):
            break
        d = unit(sub(m.points[i], centre))
        p = tuple(m.points[i][k] + off * d[k] for k in range(3))
        out += layer_label(m, {"text": name, "at": p, "size": layer.get("size", 20),
                               "color": layer.get("color", (0, 0, 0))})
    return out


LAYERS = {"hexes": layer_hexes, "cells": layer_cells, "wireframe": layer_wireframe, "dual_sheets": layer_dual_sheets,
          "sheet_edges": layer_sheet_edges, "dual_chords": layer_dual_chords,
          "sheet_traces": layer_sheet_traces,
          "lines": layer_lines, "label": layer_label,
          "point_labels": layer_point_labels}


def set_camera(ren, m, cam):
    b = m.bounds
    centre = ((b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2)
    d = unit(cam.get("direction", (-1.0, -1.6, -1.1)))  # from the eye to the centre
    camera = ren.GetActiveCamera()
    camera.SetFocalPoint(*centre)
    dist = 3 * diag(m)
    camera.SetPosition(centre[0] - d[0] * dist, centre[1] - d[1] * dist, centre[2] - d[2] * dist)
    camera.SetViewUp(*cam.get("up", (0, 0, 1)))
    if cam.get("parallel", False):
        camera.ParallelProjectionOn()
    camera.SetViewAngle(cam.get("view_angle", 20))
    ren.ResetCamera()
    camera.Zoom(cam.get("zoom", 1.0))
    ren.ResetCameraClippingRange()


def panel_title(panel, data_dir, name):
    """The panel's title, or with "title_from" {json, path, format} one filled in from a JSON
    file of the run (e.g. report.json's extraction.subsets.0): the object's keys, and
    valid_text ("valid mesh" / "invalid mesh") when it has "valid"."""
    src = panel.get("title_from")
    if not src:
        return panel.get("title", "")
    path = os.path.join(data_dir, src["json"])
    try:
        with open(path) as f:
            obj = json.load(f)
        for key in [k for k in src.get("path", "").split(".") if k]:
            obj = obj[int(key)] if isinstance(obj, list) else obj[key]
    except (OSError, ValueError, KeyError, IndexError) as e:
        die("%s: title from %s (%s): %s" % (name, path, src.get("path", ""), e))
    fields = dict(obj)
    if "valid" in fields:
        fields["valid_text"] = "valid mesh" if fields["valid"] else "invalid mesh"
    return src["format"].format(**fields)


def render_figure(fig, data_dir, out_dir, panel_size_override=None):
    pw, ph = panel_size_override or fig.get("panel_size", [400, 300])
    panels = fig["panels"]
    cols = fig.get("columns", len(panels))
    rows = (len(panels) + cols - 1) // cols
    win = vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetSize(cols * pw, rows * ph)
    win.SetMultiSamples(0)
    win.SetAlphaBitPlanes(1)
    win.SetNumberOfLayers(2)
    meshes = {}
    for i, panel in enumerate(panels):
        r, c = divmod(i, cols)
        ren = vtkRenderer()
        ren.SetViewport(c / cols, 1 - (r + 1) / rows, (c + 1) / cols, 1 - r / rows)
        ren.SetBackground(1, 1, 1)
        ren.SetUseDepthPeeling(1)
        ren.SetMaximumNumberOfPeels(50)
        ren.SetOcclusionRatio(0.0)
        over = vtkRenderer()  # layers with "overlay": drawn over the others (2D traces)
        over.SetViewport(*ren.GetViewport())
        over.SetLayer(1)
        over.SetActiveCamera(ren.GetActiveCamera())
        path = os.path.join(data_dir, panel["file"])
        if path not in meshes:
            meshes[path] = Mesh(path)
        m = meshes[path]
        for layer in panel["layers"]:
            lm = m
            if "file" in layer:
                lp = os.path.join(data_dir, layer["file"])
                if lp not in meshes:
                    meshes[lp] = Mesh(lp)
                lm = meshes[lp]
            if layer["type"] not in LAYERS:
                die("%s: unknown layer type %s" % (fig["name"], layer["type"]))
            for a in LAYERS[layer["type"]](lm, layer):
                (over if layer.get("overlay") else ren).AddActor(a)
        set_camera(ren, m, panel.get("camera", {}))
        title = panel_title(panel, data_dir, fig["name"])
        if title:
            t = vtkTextActor()
            t.SetInput(title)
            tp = t.GetTextProperty()
            tp.SetFontSize(max(12, ph // 22))
            tp.SetColor(0, 0, 0)
            tp.SetJustificationToCentered()
            tp.SetVerticalJustificationToTop()
            t.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
            t.GetPositionCoordinate().SetValue(0.5, 0.97)
            ren.AddActor2D(t)
        win.AddRenderer(ren)
        win.AddRenderer(over)
    for i in range(len(panels), rows * cols):  # empty grid cells: white, not black
        r, c = divmod(i, cols)
        blank = vtkRenderer()
        blank.SetViewport(c / cols, 1 - (r + 1) / rows, (c + 1) / cols, 1 - r / rows)
        blank.SetBackground(1, 1, 1)
        win.AddRenderer(blank)
    win.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.ReadFrontBufferOff()
    grab.Update()
    out = os.path.join(out_dir, fig["name"] + ".png")
    w = vtkPNGWriter()
    w.SetFileName(out)
    w.SetCompressionLevel(9)
    w.SetInputConnection(grab.GetOutputPort())
    w.Write()
    win.Finalize()
    print("render.py: wrote %s (%dx%d)" % (out, cols * pw, rows * ph))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--spec", required=True, help="figures JSON")
    ap.add_argument("--data", required=True, help="folder of the VTK files the spec names")
    ap.add_argument("--out", required=True, help="folder for the PNGs")
    ap.add_argument("--only", default="", help="comma-separated figure names")
    ap.add_argument("--panel-size", default="", help="WxH, overrides the spec's panel size")
    args = ap.parse_args()
    try:
        with open(args.spec) as f:
            spec = json.load(f)
    except (OSError, ValueError) as e:
        die("%s: %s" % (args.spec, e))
    only = [s for s in args.only.split(",") if s]
    size = None
    if args.panel_size:
        size = [int(v) for v in args.panel_size.lower().split("x")]
    os.makedirs(args.out, exist_ok=True)
    names = [f["name"] for f in spec["figures"]]
    for o in only:
        if o not in names:
            die("--only: no figure '%s' in %s" % (o, args.spec))
    for fig in spec["figures"]:
        if only and fig["name"] not in only:
            continue
        missing = [p["file"] for p in fig["panels"] if not os.path.isfile(os.path.join(args.data, p["file"]))]
        if missing:
            print("render.py: skip %s: missing input %s%s" % (
                fig["name"], ", ".join(sorted(set(missing))),
                (" (" + fig["needs"] + ")") if fig.get("needs") else ""), file=sys.stderr)
            continue
        render_figure(fig, args.data, args.out, size)


if __name__ == "__main__":
    main()
