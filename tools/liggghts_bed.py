#!/usr/bin/python3
"""Write a cargodyn particle frame as a LIGGGHTS bed: a data file (atom_style granular, one line
`id type diameter density x y z` per sphere) and an ASCII STL of the closed box tank, both with the
tank's corner at the origin.

cargodyn's box tank is centred on the origin of the tank frame (the reference point), so every
position is shifted by half the box: x_liggghts = x_tank + (L/2, W/2, H/2).

usage: liggghts_bed.py FRAME.vtp LENGTH WIDTH HEIGHT DENSITY OUT_DIR [--cell SIZE]
  FRAME.vtp  a particles/frame_*.vtp of a cargodyn run (frame_00000.vtp: the settled bed at t = 0)
  writes OUT_DIR/bed.data and OUT_DIR/tank.stl
"""
import argparse
import pathlib
import re
import struct
import sys

import numpy as np


def read_vtp(path):
    """The point data and points of a cargodyn VTK PolyData file (appended raw or ascii)."""
    raw = pathlib.Path(path).read_bytes()
    start = raw.find(b"<AppendedData")
    head = raw if start < 0 else raw[:start]
    text = head.decode("utf-8", "replace")
    arrays = {}
    appended = b""
    if start >= 0:
        underscore = raw.index(b"_", start)
        appended = raw[underscore + 1:]
    for m in re.finditer(r"<DataArray ([^>]*?)(/?)>", text):
        attrs = dict(re.findall(r'(\w+)="([^"]*)"', m.group(1)))
        name = attrs["Name"]
        dtype = {"Float64": "<f8", "Int64": "<i8"}[attrs["type"]]
        comps = int(attrs.get("NumberOfComponents", "1"))
        if attrs.get("format") == "appended":
            off = int(attrs["offset"])
            (nbytes,) = struct.unpack("<Q", appended[off:off + 8])
            values = np.frombuffer(appended[off + 8:off + 8 + nbytes], dtype=dtype)
        else:
            body = text[m.end():text.index("</DataArray>", m.end())]
            values = np.array(body.split(), dtype=dtype)
        arrays[name] = values.reshape(-1, comps) if comps > 1 else values
    return arrays


def write_box_stl(path, lx, ly, lz):
    """Two triangles per face, normals inward (LIGGGHTS' walls are two-sided)."""
    faces = [
        ((0, 0, 0), (lx, 0, 0), (0, ly, 0), (0, 0, 1)),
        ((0, 0, lz), (0, ly, 0), (lx, 0, 0), (0, 0, -1)),
        ((0, 0, 0), (0, 0, lz), (lx, 0, 0), (0, 1, 0)),
        ((0, ly, 0), (lx, 0, 0), (0, 0, lz), (0, -1, 0)),
        ((0, 0, 0), (0, ly, 0), (0, 0, lz), (1, 0, 0)),
        ((lx, 0, 0), (0, 0, lz), (0, ly, 0), (-1, 0, 0)),
    ]
    with open(path, "w") as f:
        f.write("solid tank\n")
        for o, u, v, n in faces:
            p = lambda a, b: tuple(o[k] + a * u[k] + b * v[k] for k in range(3))
            for tri in ((p(0, 0), p(1, 0), p(1, 1)), (p(0, 0), p(1, 1), p(0, 1))):
                f.write(" facet normal %g %g %g\n  outer loop\n" % n)
                for q in tri:
                    f.write("   vertex %.9g %.9g %.9g\n" % q)
                f.write("  endloop\n endfacet\n")
        f.write("endsolid tank\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("frame")
    ap.add_argument("length", type=float)
    ap.add_argument("width", type=float)
    ap.add_argument("height", type=float)
    ap.add_argument("density", type=float)
    ap.add_argument("out_dir")
    a = ap.parse_args()

    d = read_vtp(a.frame)
    x = d["Points"] + np.array([a.length, a.width, a.height]) / 2.0
    r = d["radius"]
    ids = d.get("id", np.arange(len(r)))
    lo = x - r[:, None]
    hi = x + r[:, None]
    box = np.array([a.length, a.width, a.height])
    # a settled sphere may overlap a wall by its contact overlap, not by more than a tenth of r
    if (lo < -0.1 * r[:, None]).any() or (hi > box + 0.1 * r[:, None]).any():
        sys.exit(f"{a.frame}: spheres outside the box [0,{a.length}]x[0,{a.width}]x[0,{a.height}]")
    out = pathlib.Path(a.out_dir)
    out.mkdir(parents=True, exist_ok=True)
    margin = 0.01
    with open(out / "bed.data", "w") as f:
        f.write(f"LIGGGHTS data file: cargodyn settled bed {a.frame}\n\n")
        f.write(f"{len(r)} atoms\n1 atom types\n\n")
        f.write(f"{-margin:.6f} {a.length + margin:.6f} xlo xhi\n")
        f.write(f"{-margin:.6f} {a.width + margin:.6f} ylo yhi\n")
        f.write(f"{-margin:.6f} {a.height + margin:.6f} zlo zhi\n\nAtoms\n\n")
        for k in range(len(r)):
            f.write("%d 1 %.17g %.17g %.17g %.17g %.17g\n"
                    % (k + 1, 2 * r[k], a.density, x[k, 0], x[k, 1], x[k, 2]))
    write_box_stl(out / "tank.stl", a.length, a.width, a.height)
    mass = a.density * 4.0 / 3.0 * np.pi * np.sum(r ** 3)
    print(f"{out}/bed.data: {len(r)} spheres, mass {mass:.6g} kg, "
          f"z range {lo[:, 2].min():.4g}..{hi[:, 2].max():.4g} m; {out}/tank.stl")


if __name__ == "__main__":
    main()
