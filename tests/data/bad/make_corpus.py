#!/usr/bin/env python3
"""Writes the bad-input corpus of this folder (README.md lists every file and its outcome).

Deterministic: running it again rewrites the same bytes. Standard library only.
  python3 tests/data/bad/make_corpus.py
Files that must be big (the 2-million-triangle STL) or that cannot be committed (a directory,
an unreadable file) are made at test time by tests/app/commands/bad_input_test.cpp instead.
"""
import math
import os
import random
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
BOX_STL = os.path.join(HERE, "..", "box_25mm.stl")  # 12 facets, binary


def write(name, data):
    if isinstance(data, str):
        data = data.encode("utf-8")
    assert len(data) < 100_000, name
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


# --- building blocks --------------------------------------------------------------------------

# Unit cube, outward (counter-clockwise seen from outside), 8 vertices and 12 triangles.
CUBE_V = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
CUBE_F = [(0, 2, 1), (0, 3, 2),  # z = 0
          (4, 5, 6), (4, 6, 7),  # z = 1
          (0, 1, 5), (0, 5, 4),  # y = 0
          (1, 2, 6), (1, 6, 5),  # x = 1
          (2, 3, 7), (2, 7, 6),  # y = 1
          (3, 0, 4), (3, 4, 7)]  # x = 0


def obj(vertices, faces, extra="", header="# dkgrasp bad-input corpus\n"):
    lines = [header]
    lines += ["v %r %r %r\n" % tuple(float(x) for x in v) for v in vertices]
    lines += ["f " + " ".join(str(i + 1) for i in f) + "\n" for f in faces]
    return "".join(lines) + extra


def cube(offset=(0, 0, 0), scale=1.0):
    return [tuple(scale * c + o for c, o in zip(v, offset)) for v in CUBE_V], list(CUBE_F)


def merge(*parts):
    vertices, faces = [], []
    for v, f in parts:
        base = len(vertices)
        vertices += v
        faces += [tuple(i + base for i in t) for t in f]
    return vertices, faces


def flip(face):
    return (face[0], face[2], face[1])


def voxel_surface(cells):
    """Closed outward surface of a set of unit voxels (x, y, z), two triangles per open side."""
    cells = set(cells)
    index, vertices, faces = {}, [], []

    def vid(p):
        if p not in index:
            index[p] = len(vertices)
            vertices.append(p)
        return index[p]

    # Each side: neighbour offset and its four corners, counter-clockwise seen from outside.
    sides = [((-1, 0, 0), [(0, 0, 0), (0, 0, 1), (0, 1, 1), (0, 1, 0)]),
             ((1, 0, 0), [(1, 0, 0), (1, 1, 0), (1, 1, 1), (1, 0, 1)]),
             ((0, -1, 0), [(0, 0, 0), (1, 0, 0), (1, 0, 1), (0, 0, 1)]),
             ((0, 1, 0), [(0, 1, 0), (0, 1, 1), (1, 1, 1), (1, 1, 0)]),
             ((0, 0, -1), [(0, 0, 0), (0, 1, 0), (1, 1, 0), (1, 0, 0)]),
             ((0, 0, 1), [(0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)])]
    for c in sorted(cells):
        for (dx, dy, dz), corners in sides:
            if (c[0] + dx, c[1] + dy, c[2] + dz) in cells:
                continue
            q = [vid((c[0] + a, c[1] + b, c[2] + d)) for a, b, d in corners]
            faces += [(q[0], q[1], q[2]), (q[0], q[2], q[3])]
    return vertices, faces


def stl_binary(triangles, count=None, header=b"dkgrasp bad-input corpus"):
    body = b"".join(struct.pack("<12fH", 0, 0, 0, *a, *b, *c, 0) for a, b, c in triangles)
    return header.ljust(80, b"\0")[:80] + struct.pack("<I", len(triangles) if count is None else
                                                      count) + body


def stl_ascii(triangles, name="tetrahedron", extra_vertex=None, end=True, upper=False):
    """ASCII STL, 7 lines a facet after the solid line: facet k starts on line 2 + 7 k.
    extra_vertex=(k, p) gives facet k a fourth vertex p."""
    lines = ["solid %s" % name]
    for k, corners in enumerate(triangles):
        if extra_vertex is not None and extra_vertex[0] == k:
            corners = list(corners) + [extra_vertex[1]]
        lines += ["  facet normal 0 0 0", "    outer loop"]
        lines += ["      vertex %r %r %r" % tuple(float(x) for x in c) for c in corners]
        lines += ["    endloop", "  endfacet"]
    if end:
        lines.append("endsolid %s" % name)
    text = "\n".join(lines) + "\n"
    return text.upper() if upper else text


def box_stl():
    with open(BOX_STL, "rb") as f:
        return f.read()


def garbage(seed, size=4096):
    rng = random.Random(seed)
    return bytes(rng.randrange(256) for _ in range(size))


def ply_ascii(vertex_count, face_count, vertices, faces):
    head = ("ply\nformat ascii 1.0\ncomment dkgrasp bad-input corpus\nelement vertex %d\n"
            "property float x\nproperty float y\nproperty float z\nelement face %d\n"
            "property list uchar int vertex_indices\nend_header\n") % (vertex_count, face_count)
    return (head + "".join("%g %g %g\n" % v for v in vertices) +
            "".join("3 %d %d %d\n" % f for f in faces))


def ply_binary(vertex_count, face_count, vertices, faces):
    head = ("ply\nformat binary_little_endian 1.0\ncomment dkgrasp bad-input corpus\n"
            "element vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
            "element face %d\nproperty list uchar int vertex_indices\nend_header\n") % (
                vertex_count, face_count)
    return (head.encode() + b"".join(struct.pack("<3f", *v) for v in vertices) +
            b"".join(struct.pack("<B3i", 3, *f) for f in faces))


TEXT = ("Dear reader,\nthis file has a mesh's name but holds a letter. It has no vertices,\n"
        "no faces, and no intention of becoming a mesh.\nYours, the corpus\n")

# --- files that must be refused (exit 3) ------------------------------------------------------

write("empty.obj", b"")
write("empty.stl", b"")

box = box_stl()
write("truncated.stl", box[:84 + 50 * 5 + 17])  # cut inside the sixth facet
write("stl_count_too_high.stl", box[:80] + struct.pack("<I", 100) + box[84:])
# The largest count a header holds: refused from the file size alone, nothing allocated.
write("stl_count_4_billion.stl", box[:80] + struct.pack("<I", 0xFFFFFFFF) + box[84:])
# Found by the fuzzer: assimp's message quotes the solid's name, and a loader that took any
# message mentioning "bad_alloc" for out of memory said so (exit 1) for this 36-byte file.
write("stl_solid_named_bad_alloc.stl", "solid bad_alloc\nendsolid bad_alloc\n")
write("stl_solid_header_count_lies.stl",
      b"solid box exported by a tool".ljust(80, b" ") + struct.pack("<I", 100) + box[84:])
write("stl_shorter_than_header.stl", box[:50])
write("stl_no_triangles.stl", box[:80] + struct.pack("<I", 0))

v, f = cube()
write("nan_vertex.obj", obj(v[:1] + [(float("nan"), 0, 0)] + v[2:], f))
write("inf_vertex.obj", obj(v, f).replace("v 1.0 1.0 1.0", "v inf 1.0 1.0"))
nan_box = bytearray(box)
struct.pack_into("<f", nan_box, 84 + 12, float("nan"))  # first facet, first vertex, x
write("nan_vertex.stl", bytes(nan_box))
write("inf_vertex.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 inf 0\n0 0 1\n"
      "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")

tet = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\n"
write("obj_index_out_of_range.obj", tet + "f 2 3 9\n")
write("obj_negative_index_out_of_range.obj", tet + "f -1 -2 -9\n")
write("obj_index_zero.obj", tet + "f 2 3 0\n")
write("obj_bad_index_token.obj", tet + "f 2 3 four\n")
write("obj_vertex_with_two_coordinates.obj", "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
write("zero_area_faces.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nf 1 2 3\nf 2 3 4\nf 1 2 4\n")
write("all_vertices_coincide.obj", "v 1 2 3\nv 1 2 3\nv 1 2 3\nf 1 2 3\n")
v, f = cube(scale=1e300)
write("extent_too_large.obj", obj(v, f))
# A 1 x 1 x 1e-7 slab: thinner than the weld distance (1e-7 of its diagonal), it welds flat.
write("thinner_than_weld_distance.obj", obj([(x, y, 1e-7 * z) for x, y, z in CUBE_V], CUBE_F))
write("prose.obj", TEXT)
write("prose.stl", TEXT)
write("prose.ply", TEXT)
write("garbage.bin", garbage(1))
write("garbage.obj", garbage(2))
write("garbage.stl", garbage(3))
write("garbage.ply", garbage(4))
write("garbage.off", garbage(5))
write("bad_header.off", "OFX\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
      "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
write("off_counts_lie.off", "OFF\n4 6 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
      "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
write("off_index_out_of_range.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
      "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 7\n")
tet_v = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
tet_f = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
write("ply_vertex_count_lies.ply", ply_ascii(100, 4, tet_v, tet_f))
write("ply_face_count_lies.ply", ply_ascii(4, 40, tet_v, tet_f))
write("ply_binary_vertex_count_lies.ply", ply_binary(5, 4, tet_v, tet_f))
write("ply_binary_truncated.ply", ply_binary(4, 4, tet_v, tet_f)[:-7])
write("only_points_and_lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
      "p 1\np 2 3\nl 1 2\nl 2 3 4\nf 1 2\n")
write("only_comments.obj", "# an OBJ file\n# with nothing in it but comments\n\n")
write("vertices_only.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n")
tet_corners = [[tet_v[i] for i in t] for t in tet_f]
# OpenSCAD's test file toomanyvertices.stl: a facet with four vertices (facet 1, line 9).
write("ascii_stl_four_vertices.stl", stl_ascii(tet_corners, extra_vertex=(1, (1, 1, 1))))
write("ascii_stl_misspelt_keyword.stl", stl_ascii(tet_corners).replace("vertex", "vertx", 2)
      .replace("vertx", "vertex", 1))  # the second vertex, on line 5
# A NUL after the first coordinate of line 4: the first 512 bytes are not text any more, and the
# loader took the file for a binary STL ("header claims 538976288 triangles but the file
# holds 9").
write("ascii_stl_stray_binary_byte.stl", stl_ascii(tet_corners).replace(
    "vertex 0.0 0.0 0.0", "vertex 0.0\0 0.0 0.0", 1))
# An executable renamed .stl, like /bin/ls (an ELF header; bytes 80-83 of /bin/ls say 64):
# its size is not that of 64 facets, and what follows them is not padding.
elf = bytearray(garbage(6))
elf[0:16] = b"\x7fELF\x02\x01\x01" + bytes(9)
struct.pack_into("<I", elf, 80, 64)
write("stl_executable_renamed.stl", bytes(elf))
write("stl_count_too_low.stl", box[:80] + struct.pack("<I", 10) + box[84:])
# Flat and nearly flat: no volume for the model, nor for a grasp around it.
write("single_triangle.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
grid = 6
vs = [(i, j, 0) for j in range(grid) for i in range(grid)]
fs = []
for j in range(grid - 1):
    for i in range(grid - 1):
        a = j * grid + i
        fs += [(a, a + 1, a + grid + 1), (a, a + grid + 1, a + grid)]
write("flat_grid.obj", obj(vs, fs))
# A closed 1 x 1 x 1e-5 box: thicker than the weld distance (1.4e-7), thinner than 1e-4 of its
# diagonal.
write("near_flat_slab.obj", obj([(x, y, 1e-5 * z) for x, y, z in CUBE_V], CUBE_F))
write("ascii_stl_truncated.stl",
      "solid cut\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n"
      "  vertex 0 1 0\n endloop\nendfacet\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 1\n"
      "  vertex 1 0")

# --- files that load and run, with warnings (exit 0) ------------------------------------------

v, f = cube(scale=1e30)
write("coordinates_1e30.obj", obj(v, f))
v, f = cube(scale=1e-30)
write("coordinates_1e-30.obj", obj(v, f))
v, f = cube(offset=(1e6, -2e6, 3e6))
write("far_from_origin.obj", obj(v, f))

# A cube with a fin triangle on its edge 1-5 (x = 1, y = 0): three triangles on one edge.
v, f = cube()
write("non_manifold_fan.obj", obj(v + [(1.5, -0.5, 0.5)], f + [(1, 5, 8)]))
# Two cubes sharing only the corner (1, 1, 1).
write("non_manifold_vertex.obj", obj(*merge(cube(), cube(offset=(1, 1, 1)))))
v, f = cube()
write("flipped_faces.obj", obj(v, [flip(t) if i in (2, 3, 6, 7) else t for i, t in enumerate(f)]))
write("inside_out.obj", obj(v, [flip(t) for t in f]))
write("several_components.obj",
      obj(*merge(cube(), cube(offset=(3, 0, 0)), cube(offset=(0, 3, 0), scale=0.5))))
write("open_box.obj", obj(v, f[:2] + f[4:]))  # no lid: the z = 1 face is missing
# Found by the fuzzer: flipped_faces.obj with the corner (1, 1, 1) pulled out to x = 150. The
# spherical parameterisation of this 8-vertex spike does not tile the sphere, and locating a
# direction in it found no triangle (index -1, read out of bounds).
pulled = [(150.0, 1.0, 1.0) if c == (1, 1, 1) else c for c in v]
write("cube_vertex_pulled_far.obj",
      obj(pulled, [flip(t) if i in (2, 3, 6, 7) else t for i, t in enumerate(f)]))
# A 7 x 3 plate, one cell thick, with three square holes: closed, genus 3.
write("genus3_plate.obj", obj(*voxel_surface(
    [(x, y, 0) for x in range(7) for y in range(3) if not (y == 1 and x in (1, 3, 5))])))
write("été cube 3.obj", obj(*cube(scale=2.0)))
# After the last facet: fewer bytes than a facet (a line end), and zeros to a 1024-byte block.
write("stl_trailing_bytes_under_one_facet.stl", box + b"\r\n")
write("stl_zero_padding.stl", box + bytes(1024 - len(box)))
write("ascii_stl_upper_case.stl", stl_ascii(tet_corners, upper=True).replace("\n", "\r\n"))
write("ascii_stl_no_endsolid.stl", stl_ascii(tet_corners, end=False))
write("duplicate_face.obj", obj(v, f + [f[4]]))
# A triangle through the cube's middle, wound both ways: a zero-thickness sheet inside.
write("fin_both_windings.obj", obj(v, f + [(0, 2, 6), (0, 6, 2)]))
write("degenerate_faces.obj", obj(v + [(0.5, 0, 0)], f + [(0, 8, 1), (0, 0, 3)]))
write("unknown_statements.obj", obj(v, f, extra="frobnicate 1 2 3\nhello\n"))
write("nan_in_unused_vertex.obj", obj(v + [(float("nan"), 0, 0)], f))
write("points_and_lines_mixed.obj", obj(v, f, extra="l 1 2\np 3\n"))
write("crlf_bom.obj", "\ufeff" + obj(v, f).replace("\n", "\r\n"))
write("quads_and_ngon.obj",
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "v 0.5 0.5 1.5\n"
      "f 1 4 3 2\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n"  # quads; the roof below
      "f 5 6 9\nf 6 7 9\nf 7 8 9\nf 8 5 9\n")
# A Moebius strip: no consistent orientation exists.
n = 8
mv, mf = [], []
for i in range(n):
    angle, twist = 2 * math.pi * i / n, math.pi * i / n
    centre = (math.cos(angle), math.sin(angle), 0.0)
    across = (math.cos(twist) * math.cos(angle), math.cos(twist) * math.sin(angle),
              math.sin(twist))
    mv.append(tuple(c - 0.3 * a for c, a in zip(centre, across)))
    mv.append(tuple(c + 0.3 * a for c, a in zip(centre, across)))
for i in range(n):
    a, b = 2 * i, 2 * i + 1
    c, d = 2 * ((i + 1) % n), 2 * ((i + 1) % n) + 1
    if i == n - 1:
        c, d = d, c
    mf += [(a, c, b), (b, c, d)]
write("moebius.obj", obj(mv, mf))
write("ply_binary_cube.ply", ply_binary(8, 12, CUBE_V, CUBE_F))
write("off_with_comments.off", "# written by a tool\nOFF\n# counts\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n"
      "0 0 1\n# faces\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
