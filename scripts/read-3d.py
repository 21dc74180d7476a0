#!/usr/bin/env python3
"""Read cempack's 3D export back with the field's own readers and print what they see, as
one JSON object keyed by file name.

  .vtp   VTK's XML PolyData reader (the reader ParaView uses): points, lines, array names,
         the cell (field data), line lengths, the sum of every numeric cell array.
  .data  OVITO: the LAMMPS data file (particles, radii, bonds, cell) and the dump local
         file beside it (FILE.bonds) through OVITO's Load trajectory modifier: the bond
         properties, bond lengths with OVITO's periodic images.

Usage: scripts/read-3d.py FILE.vtp FILE.data ...
Exit status 3 (with the reason on stderr) when a reader is not installed:
  pip install vtk (or --no-deps vtk) for .vtp; pip install ovito for .data.
"""

import json
import math
import sys


def missing(module, exc):
    print(f"read-3d: {module} is not installed ({exc})", file=sys.stderr)
    sys.exit(3)


def read_vtp(path):
    try:
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    except ImportError as e:
        missing("vtk", e)
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    if reader.GetErrorCode() != 0:
        raise SystemExit(f"read-3d: VTK could not read {path}")
    d = reader.GetOutput()
    pts = d.GetPoints()

    def arrays(data):
        return [data.GetArrayName(k) for k in range(data.GetNumberOfArrays())]

    def total(a):
        n, c = a.GetNumberOfTuples(), a.GetNumberOfComponents()
        return sum(abs(a.GetComponent(t, k)) for t in range(n) for k in range(c))

    lengths = []
    lines = d.GetLines()
    lines.InitTraversal()
    from vtkmodules.vtkCommonCore import vtkIdList

    ids = vtkIdList()
    while lines.GetNextCell(ids):
        a, b = pts.GetPoint(ids.GetId(0)), pts.GetPoint(ids.GetId(1))
        lengths.append(math.dist(a, b))
    cd, fd = d.GetCellData(), d.GetFieldData()
    field = {}
    for name in arrays(fd):
        a = fd.GetArray(name)
        field[name] = [a.GetComponent(0, k) for k in range(a.GetNumberOfComponents())]
    return {
        "points": d.GetNumberOfPoints(),
        "lines": d.GetNumberOfLines(),
        "point_arrays": arrays(d.GetPointData()),
        "cell_arrays": arrays(cd),
        "cell_array_tuples": {n: cd.GetArray(n).GetNumberOfTuples() for n in arrays(cd)},
        "cell_sums": {n: total(cd.GetArray(n)) for n in arrays(cd)},
        "field": field,
        "images": int(sum(d.GetPointData().GetArray("image").GetValue(k) for k in range(d.GetNumberOfPoints()))),
        "min_line_length": min(lengths) if lengths else 0.0,
        "max_line_length": max(lengths) if lengths else 0.0,
        "radius_min": d.GetPointData().GetArray("radius").GetRange()[0],
    }


def dump_columns(path):
    """The property names of the ENTRIES line of a LAMMPS dump local file."""
    with open(path) as f:
        for line in f:
            if line.startswith("ITEM: ENTRIES"):
                return line.split()[2:]
    raise SystemExit(f"read-3d: {path} has no ITEM: ENTRIES line")


def read_data(path):
    try:
        from ovito.io import import_file
        from ovito.modifiers import LoadTrajectoryModifier
    except ImportError as e:
        missing("ovito", e)
    import numpy as np

    pipeline = import_file(path)
    plain = pipeline.compute()
    bonds_path = path[: -len(".data")] + ".bonds"
    cols = dump_columns(bonds_path)
    names = {"index": None, "batom1": "Particle Identifiers.1",
             "batom2": "Particle Identifiers.2", "btype": "Bond Type"}
    mod = LoadTrajectoryModifier()
    mod.source.load(bonds_path, columns=[names.get(c, c) for c in cols])
    pipeline.modifiers.append(mod)
    d = pipeline.compute()
    p, b = d.particles, d.particles.bonds
    pos = np.asarray(p.positions)
    topo = np.asarray(b.topology)
    cell = np.asarray(d.cell[:, :3])
    img = np.asarray(b["Periodic Image"]) if "Periodic Image" in b else np.zeros_like(topo)
    vec = pos[topo[:, 1]] - pos[topo[:, 0]] + img @ cell.T
    length = np.linalg.norm(vec, axis=1)
    props = [k for k in b.keys()]
    return {
        "particles": p.count,
        "particle_properties": list(p.keys()),
        "radius_min": float(np.min(p["Radius"])),
        "bonds_in_data_file": plain.particles.bonds.count,
        "bonds": b.count,
        "bond_properties": props,
        "bond_sums": {k: float(np.abs(np.asarray(b[k])).sum()) for k in props
                      if k not in ("Topology", "Periodic Image", "Particle Identifiers")
                      and np.asarray(b[k]).dtype.kind in "fiu"},
        "cell": [float(cell[k][k]) for k in range(3)],
        "pbc": list(d.cell.pbc),
        "min_bond_length": float(length.min()) if len(length) else 0.0,
        "max_bond_length": float(length.max()) if len(length) else 0.0,
    }


def main(paths):
    out = {}
    for path in paths:
        if path.endswith(".vtp"):
            out[path] = read_vtp(path)
        elif path.endswith(".data"):
            out[path] = read_data(path)
        else:
            raise SystemExit(f"read-3d: {path}: expected .vtp or .data")
    print(json.dumps(out))


if __name__ == "__main__":
    main(sys.argv[1:])
