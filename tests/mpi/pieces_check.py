#!/usr/bin/python3
"""A distributed run written a piece per rank ([run] output_pieces = "per_rank") against the
same run on one rank: every frame of result.pvd, read by VTK's own parallel readers (those of
ParaView: vtkXMLPPolyDataReader, vtkXMLPUnstructuredGridReader), holds the one-rank frame's
values exactly. Particles are matched by particle_id; FE cells in order (one element block:
the ranks' stretches follow each other), with the coordinates of each cell's nodes.

    pieces_check.py ONE_RANK_DIR PIECES_DIR NRANKS
Exit 0 equal (prints a line), 1 a difference (says which).
"""
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def frames(d):
    out = {}
    for ds in ET.parse(os.path.join(d, "result.pvd")).getroot().iter("DataSet"):
        out.setdefault(ds.get("part"), []).append(os.path.join(d, ds.get("file")))
    return out


def read(path):
    readers = {".vtp": vtk.vtkXMLPolyDataReader, ".pvtp": vtk.vtkXMLPPolyDataReader,
               ".vtu": vtk.vtkXMLUnstructuredGridReader, ".pvtu": vtk.vtkXMLPUnstructuredGridReader}
    r = readers[os.path.splitext(path)[1]]()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def arrays(data):
    return {data.GetArrayName(k): vtk_to_numpy(data.GetArray(k)) for k in range(data.GetNumberOfArrays())}


def main():
    one, many, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
    a, b = frames(one), frames(many)
    bad = []
    if sorted(a) != sorted(b) or any(len(a[k]) != len(b[k]) for k in a):
        print(f"FAIL: frames differ: {a} / {b}")
        return 1
    for f1, f2 in zip(a.get("0", []), b.get("0", [])):  # particles
        if not f2.endswith(".pvtp"):
            bad.append(f"{f2}: not a .pvtp")
            continue
        pieces = ET.parse(f2).getroot().findall(".//Piece")
        if len(pieces) != n:
            bad.append(f"{f2}: {len(pieces)} pieces, expected {n}")
        p1, p2 = read(f1), read(f2)
        d1, d2 = arrays(p1.GetPointData()), arrays(p2.GetPointData())
        o1, o2 = np.argsort(d1["particle_id"]), np.argsort(d2["particle_id"])
        x1, x2 = vtk_to_numpy(p1.GetPoints().GetData()), vtk_to_numpy(p2.GetPoints().GetData())
        if sorted(d1) != sorted(d2) or not np.array_equal(x1[o1], x2[o2]):
            bad.append(f"{f2}: points or array names differ")
        for k in d1:
            if k in d2 and not np.array_equal(d1[k][o1], d2[k][o2]):
                bad.append(f"{f2}: {k} differs")
    for f1, f2 in zip(a.get("1", []), b.get("1", [])):  # FE
        g1, g2 = read(f1), read(f2)
        c1, c2 = arrays(g1.GetCellData()), arrays(g2.GetCellData())
        if g1.GetNumberOfCells() != g2.GetNumberOfCells() or sorted(c1) != sorted(c2):
            bad.append(f"{f2}: cells or cell arrays differ")
            continue
        for k in c1:
            if not np.array_equal(c1[k], c2[k]):
                bad.append(f"{f2}: cell {k} differs")
        x1, x2 = vtk_to_numpy(g1.GetPoints().GetData()), vtk_to_numpy(g2.GetPoints().GetData())
        for c in range(g1.GetNumberOfCells()):
            i1 = [g1.GetCell(c).GetPointId(j) for j in range(g1.GetCell(c).GetNumberOfPoints())]
            i2 = [g2.GetCell(c).GetPointId(j) for j in range(g2.GetCell(c).GetNumberOfPoints())]
            if not np.array_equal(x1[i1], x2[i2]):
                bad.append(f"{f2}: the nodes of cell {c} differ")
                break
    if bad:
        print("FAIL: " + "; ".join(bad[:5]))
        return 1
    print(f"ok   {many}: {sum(len(v) for v in b.values())} frames a piece per rank on {n} ranks, "
          f"the one-rank values (VTK's parallel readers)")
    return 0


sys.exit(main())
