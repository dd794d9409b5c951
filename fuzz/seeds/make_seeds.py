#!/usr/bin/env python3
"""Writes the fuzz targets' valid seed inputs (fuzz/README.md) into this folder, one folder per
target: small closed and bounded surfaces (tetrahedron, octahedron, a cube of quads, a 4 x 4
torus, a disk) in every format, framed for the binary targets as their .cpp files describe.
Run once; the output is committed."""
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def tetrahedron():
    return [(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)], [(0, 1, 2), (0, 3, 1), (0, 2, 3), (1, 3, 2)]


def octahedron():
    v = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
    f = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]
    return v, f


def cube_quads():
    v = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
    f = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    return v, f


def torus(n=4, m=4):
    v, f = [], []
    for i in range(n):
        for j in range(m):
            a, b = 2 * math.pi * i / n, 2 * math.pi * j / m
            v.append(((2 + math.cos(b)) * math.cos(a), (2 + math.cos(b)) * math.sin(a), math.sin(b)))
    for i in range(n):
        for j in range(m):
            p, q, r, s = i * m + j, ((i + 1) % n) * m + j, ((i + 1) % n) * m + (j + 1) % m, i * m + (j + 1) % m
            f += [(p, q, r), (p, r, s)]
    return v, f


def disk():
    v = [(0, 0, 0)] + [(math.cos(2 * math.pi * k / 6), math.sin(2 * math.pi * k / 6), 0) for k in range(6)]
    f = [(0, 1 + k, 1 + (k + 1) % 6) for k in range(6)]
    return v, f


MESHES = {"tetrahedron": tetrahedron(), "octahedron": octahedron(), "cube": cube_quads(), "torus": torus(),
          "disk": disk()}


def triangles(faces):
    for p in faces:
        for k in range(1, len(p) - 1):
            yield p[0], p[k], p[k + 1]


def write(folder, name, data):
    os.makedirs(os.path.join(HERE, folder), exist_ok=True)
    with open(os.path.join(HERE, folder, name), "wb") as out:
        out.write(data if isinstance(data, bytes) else data.encode())


for name, (v, f) in MESHES.items():
    write("obj", name + ".obj", "# " + name + "\n" + "".join("v %r %r %r\n" % p for p in v) +
          "".join("f " + " ".join(str(i + 1) for i in p) + "\n" for p in f))
    write("off", name + ".off", "OFF\n%d %d 0\n" % (len(v), len(f)) + "".join("%r %r %r\n" % p for p in v) +
          "".join("%d %s\n" % (len(p), " ".join(map(str, p))) for p in f))
    write("ply_ascii", name + ".ply",
          "ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
          "element face %d\nproperty list uchar int vertex_indices\nend_header\n" % (len(v), len(f)) +
          "".join("%r %r %r\n" % p for p in v) + "".join("%d %s\n" % (len(p), " ".join(map(str, p))) for p in f))
    # fuzz_ply_binary: byte 0 = 0 (little-endian, float, uchar count, int index), the counts, the body.
    body = b"".join(struct.pack("<3f", *p) for p in v) + b"".join(
        struct.pack("<B%di" % len(p), len(p), *p) for p in f)
    write("ply_binary", name + ".bin", bytes([0, len(v), len(f)]) + body)
    tris = list(triangles(f))
    write("stl_ascii", name + ".stl", "solid %s\n" % name + "".join(
        "facet normal 0 0 0\nouter loop\n" + "".join("vertex %r %r %r\n" % v[i] for i in t) + "endloop\nendfacet\n"
        for t in tris) + "endsolid %s\n" % name)
    # fuzz_stl_binary: byte 0 = 1 (the facet count matches), then 50 bytes a facet.
    write("stl_binary", name + ".bin", bytes([1]) + b"".join(
        struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *v[i]) for i in t) + b"\0\0" for t in tris))

# fuzz_lengths: its octahedron on file vertices 1..6 (fuzz_lengths.cpp).
v, f = octahedron()
edges = sorted({tuple(sorted((t[k] + 1, t[(k + 1) % 3] + 1))) for t in f for k in range(3)})
write("lengths", "octahedron.txt", "# i j length\n" + "".join("%d %d %r\n" % (i, j, 1.0 + 0.01 * i) for i, j in edges))
write("lengths", "octahedron_crlf.txt", "".join("%d\t%d  1.5e0\r\n" % (j, i) for i, j in edges))
write("lengths", "one_missing.txt", "".join("%d %d 1\n" % e for e in edges[1:]))
write("group", "bare_list.json",
      '[{"name": "a1", "poincare": {"rotation": [0.6, 0.8], "z0": [0.5, -0.25]}},'
      ' {"name": "b1", "poincare": {"rotation": [1, 0], "z0": [0, 0.7]}}]\n')
write("group", "renormalized.json",
      '{"fuchsian_group": [{"poincare": {"rotation": [0, 2], "z0": [0.999999, 0]}}], "other": null}\n')
