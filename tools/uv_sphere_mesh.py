#!/usr/bin/env python3
"""Writes a closed UV sphere of about N triangles, the format given by the extension: .stl
(binary), .obj, .off, .ply (binary little-endian), or .ascii.stl. docs/robustness.md uses it
to measure peak memory per million triangles. Usage: uv_sphere_mesh.py N OUT"""
import math
import struct
import sys


def sphere(wanted):
    """Vertices and triangles: 2 * slices * (stacks - 1) triangles, poles as single points."""
    slices = max(3, round(math.sqrt(wanted / 2)))
    stacks = max(2, round(wanted / (2 * slices)) + 1)
    vertices = [(0.0, 0.0, 1.0)]
    for i in range(1, stacks):
        theta = math.pi * i / stacks
        for j in range(slices):
            phi = 2 * math.pi * j / slices
            vertices.append((math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi),
                             math.cos(theta)))
    vertices.append((0.0, 0.0, -1.0))
    south = len(vertices) - 1

    def ring(i, j):  # vertex of stack i (1..stacks-1), slice j
        return 1 + (i - 1) * slices + j % slices

    triangles = []
    for j in range(slices):
        triangles.append((0, ring(1, j), ring(1, j + 1)))
        triangles.append((ring(stacks - 1, j), south, ring(stacks - 1, j + 1)))
    for i in range(1, stacks - 1):
        for j in range(slices):
            a, b, c, d = ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1)
            triangles.append((a, b, d))
            triangles.append((b, c, d))
    return vertices, triangles


def write_chunked(f, items):
    """Writes an iterable of bytes in chunks (a 20-million-triangle file stays out of memory)."""
    chunk = []
    for item in items:
        chunk.append(item)
        if len(chunk) == 1 << 16:
            f.write(b"".join(chunk))
            chunk.clear()
    f.write(b"".join(chunk))


def main():
    vertices, triangles = sphere(int(sys.argv[1]))
    out = sys.argv[2]
    with open(out, "wb") as f:
        if out.endswith(".ascii.stl"):
            f.write(b"solid sphere\n")
            for t in triangles:
                f.write(b"facet normal 0 0 0\nouter loop\n")
                for k in t:
                    f.write(b"vertex %.9g %.9g %.9g\n" % vertices[k])
                f.write(b"endloop\nendfacet\n")
            f.write(b"endsolid sphere\n")
        elif out.endswith(".stl"):
            facet = struct.Struct("<12fH")
            f.write(b"dkgrasp uv_sphere_mesh.py".ljust(80, b" ") + struct.pack("<I", len(triangles)))
            write_chunked(f, (facet.pack(0, 0, 0, *vertices[a], *vertices[b], *vertices[c], 0)
                              for a, b, c in triangles))
        elif out.endswith(".obj"):
            write_chunked(f, (b"v %.9g %.9g %.9g\n" % v for v in vertices))
            write_chunked(f, (b"f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in triangles))
        elif out.endswith(".off"):
            f.write(b"OFF\n%d %d 0\n" % (len(vertices), len(triangles)))
            write_chunked(f, (b"%.9g %.9g %.9g\n" % v for v in vertices))
            write_chunked(f, (b"3 %d %d %d\n" % t for t in triangles))
        elif out.endswith(".ply"):
            f.write(b"ply\nformat binary_little_endian 1.0\nelement vertex %d\n"
                    b"property float x\nproperty float y\nproperty float z\nelement face %d\n"
                    b"property list uchar int vertex_indices\nend_header\n"
                    % (len(vertices), len(triangles)))
            write_chunked(f, (struct.pack("<3f", *v) for v in vertices))
            write_chunked(f, (struct.pack("<B3i", 3, *t) for t in triangles))
        else:
            sys.exit(f"unknown extension: {out}")
    print(f"{out}: {len(vertices)} vertices, {len(triangles)} triangles")


if __name__ == "__main__":
    main()
