#!/usr/bin/env python3
"""Regenerates the STL fixtures of tests/unit/geometry/stl_test.cpp (run in this folder).

cube_ascii.stl                  unit cube [0,1]^3, outward, 12 facets
two_compartments_ascii.stl      two unit cubes as two solids (regions 0 and 1), 0.25 m apart
bad_token_ascii.stl             cube_ascii.stl with 'vertx' on line 12
cube_binary_solid_header.stl    binary unit cube whose 80-byte header starts with "solid"
truncated_binary.stl            the binary cube cut inside facet 8
"""
import struct

V = [((i & 1), (i >> 1) & 1, (i >> 2) & 1) for i in range(8)]
FACES = [(0, 4, 6, 2), (1, 3, 7, 5), (0, 1, 5, 4), (2, 6, 7, 3), (0, 2, 3, 1), (4, 5, 7, 6)]
T = [t for q in FACES for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]


def normal(t):
    a, b, c = [V[i] for i in t]
    u = [b[k] - a[k] for k in range(3)]
    w = [c[k] - a[k] for k in range(3)]
    return (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])


def ascii(tris, name, shift=(0, 0, 0)):
    s = "solid %s\n" % name
    for t in tris:
        s += "  facet normal %g %g %g\n    outer loop\n" % normal(t)
        for i in t:
            s += "      vertex %.6f %.6f %.6f\n" % tuple(V[i][k] + shift[k] for k in range(3))
        s += "    endloop\n  endfacet\n"
    return s + "endsolid %s\n" % name


def binary(tris, header):
    out = header.ljust(80, b"\0")[:80] + struct.pack("<I", len(tris))
    for t in tris:
        out += struct.pack("<3f", *normal(t))
        for i in t:
            out += struct.pack("<3f", *V[i])
        out += struct.pack("<H", 0)
    return out


open("cube_ascii.stl", "w").write(ascii(T, "unit cube"))
open("two_compartments_ascii.stl", "w").write(ascii(T, "front") + ascii(T, "rear", (1.25, 0, 0)))
bad = ascii(T, "unit cube").split("\n")
assert bad[11].strip().startswith("vertex")
bad[11] = bad[11].replace("vertex", "vertx")
open("bad_token_ascii.stl", "w").write("\n".join(bad))
cube = binary(T, b"solid cube exported by a CAD tool that writes solid in binary headers")
open("cube_binary_solid_header.stl", "wb").write(cube)
open("truncated_binary.stl", "wb").write(cube[: 84 + 50 * 7 + 20])
