#!/usr/bin/env python3
"""Writes the small hand-made seeds of the fuzz targets (fuzz/seeds/<target>/): inputs no
shipped file provides (roadmaps, STL) and short versions of the shipped data set and models,
which libFuzzer mutates far faster than the full files. Run from anywhere; idempotent."""
import json
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
BASIS, PRIME, MASK = 1469598103934665603, 1099511628211, (1 << 64) - 1


def fnv_bytes(data):
    h = BASIS
    for b in data:
        h = ((h ^ b) * PRIME) & MASK
    return h


def fnv_words(doubles):
    h = BASIS
    for x in doubles:
        (w,) = struct.unpack("<Q", struct.pack("<d", x))
        h = ((h ^ w) * PRIME) & MASK
    return h


def write(target, name, data):
    os.makedirs(os.path.join(HERE, target), exist_ok=True)
    with open(os.path.join(HERE, target, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def hexf(x):
    return float.hex(float(x))


# Roadmaps (bodies without the checksum line: the target appends it).
def roadmap(space, dim, reals, costs, objects, verts, edges):
    out = "ompl_deform_roadmap 2\nspace %d %d %s\ncosts %s\nobjects %d\n" % (
        dim, reals, space, costs, len(objects))
    for radius, odim, pose, name in objects:
        out += "o %s %d %s %s\n" % (float.hex(radius), odim, " ".join(map(hexf, pose)), name)
    out += "vertices %d\nedges %d\n" % (len(verts), len(edges))
    for v in verts:
        out += "v " + " ".join(map(hexf, v)) + "\n"
    for e in edges:
        out += "e %d %d " % e[:2] + " ".join(map(hexf, e[2:])) + "\n"
    return out


pose = [1.0, 0, 0, 0, 1.0, 0, 0, 0, 1.0, 0.5, 0.25, 0]
se2 = roadmap("SE2", 3, 3, "deformation", [(0.67, 2, pose, "curtain")],
              [[0.0, 0.0, 0.0], [1.0, 0.5, 1.5], [2.0, -0.5, -3.0], [0.5, 1.5, 0.25]],
              [(0, 1, 1.1, 2.5, 0.5, 1.1, 2.0, 0.25), (1, 2, 1.4, 0, 0, 1.4, 0, 0),
               (0, 3, 1.6, 10.0, 1.0, 1.6, 12.0, 1.5)])
write("roadmap", "se2_deformation", se2)
write("roadmap", "r2_generic", roadmap(
    "RealVector", 2, 2, "generic", [], [[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]],
    [(0, 1, 1.41, 0, 0, 1.41, 0, 0), (1, 2, 1.41, 0, 0, 1.41, 0, 0)]))
body = se2.encode()
write("roadmap", "se2_with_checksum", body + b"checksum %016x\n" % fnv_bytes(body))

# STL, ASCII and binary, of the shipped pyramid.
verts, tris = [], []
for line in open(os.path.join(ROOT, "demos/scenes/pyramid.obj")):
    p = line.split()
    if p and p[0] == "v":
        verts.append(tuple(map(float, p[1:4])))
    elif p and p[0] == "f":
        tris.append(tuple(int(i) - 1 for i in p[1:4]))
ascii_stl = "solid pyramid\n"
binary = bytearray(b"pyramid".ljust(80, b" ") + struct.pack("<I", len(tris)))
for t in tris:
    ascii_stl += "  facet normal 0 0 0\n    outer loop\n"
    for i in t:
        ascii_stl += "      vertex %r %r %r\n" % verts[i]
    ascii_stl += "    endloop\n  endfacet\n"
    binary += struct.pack("<3f", 0, 0, 0)
    for i in t:
        binary += struct.pack("<3f", *verts[i])
    binary += struct.pack("<H", 0)
write("stl", "pyramid_ascii.stl", ascii_stl + "endsolid pyramid\n")
write("stl", "pyramid_binary.stl", bytes(binary))


# Short data sets: the first rows of the shipped ones, re-checksummed.
def short_dataset(name, rows):
    lines = open(os.path.join(ROOT, "demos/models", name)).read().split("\n")
    header = json.loads(lines[1])
    body = ""
    for line in lines[3:3 + rows]:
        p = line.split()
        body += p[0] + "".join(" %s" % repr_g17(float(x)) for x in p[1:]) + "\n"
    header["checksum"] = "%016x" % fnv_bytes(body.encode())
    return "%s\n%s\nrows %d\n%send\n" % (lines[0], json.dumps(header, separators=(",", ":")),
                                          rows, body)


def repr_g17(x):
    return "%.17g" % x


write("dataset", "curtain_2d_12rows.ds", short_dataset("curtain_2d.ds", 12))
write("dataset", "foam_cube_3d_8rows.ds", short_dataset("foam_cube_3d.ds", 8))


# Short models: the shipped headers with a few training rows.
def short_model(path, rows, cholesky=False, strategy=None):
    with open(path, "rb") as f:
        magic = f.readline()
        header = json.loads(f.readline())
        payload = f.read()
    d = header["input_dim"]
    n0 = header["rows"]
    doubles = struct.unpack("<%dd" % (len(payload[:-5]) // 8), payload[:-5])
    x = list(doubles[:n0 * d][:rows * d])
    y = list(doubles[n0 * d:n0 * d + n0][:rows])
    values = x + y
    if cholesky:
        lower = [0.0] * (rows * rows)
        for i in range(rows):
            lower[i * rows + i] = 1.0 + i  # column-major lower factor: a diagonal is valid
        values += lower + [0.1] * rows
        header["strategy"] = "gpf"
    if strategy:
        header["strategy"] = strategy
    header["rows"] = rows
    header["has_cholesky"] = cholesky
    header["payload_doubles"] = len(values)
    header["payload_checksum"] = "%016x" % fnv_words(values)
    blob = struct.pack("<%dd" % len(values), *values)
    return magic + json.dumps(header, separators=(",", ":")).encode() + b"\n" + blob + b"\nend\n"


models = os.path.join(ROOT, "demos/models")
write("model", "curtain_2d_6rows.gpm", short_model(os.path.join(models, "curtain_2d.gpm"), 6))
write("model", "curtain_2d_4rows_gpf.gpm",
      short_model(os.path.join(models, "curtain_2d.gpm"), 4, cholesky=True))
write("model", "curtain_2d_6rows_idw.gpm",
      short_model(os.path.join(models, "curtain_2d.gpm"), 6, strategy="idw"))
write("model", "foam_cube_3d_6rows.gpm", short_model(os.path.join(models, "foam_cube_3d.gpm"), 6))
write("model", "curtain_2d_v1_5rows.gpm",
      short_model(os.path.join(ROOT, "tests/gp/data/curtain_2d_v1.gpm"), 5))


def png16(rows):
    """A 16-bit grayscale PNG of the given rows of values."""
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff))
    raw = b"".join(b"\x00" + b"".join(struct.pack(">H", v) for v in r) for r in rows)
    ihdr = struct.pack(">IIBBBBB", len(rows[0]), len(rows), 16, 0, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(raw)) +
            chunk(b"IEND", b""))


# fuzz_depth_image: the first byte picks the fuzzed file (even: the PNG, odd: the YAML).
write("depth_image", "png", b"\x00" + png16([[1000, 0], [2000, 65535]]))
write("depth_image", "yaml", b"\x01" + b"format: ompl_deform-depth-camera\nfx: 2\nfy: 2\ncx: 1\n"
      b"cy: 1\ndepth_scale: 0.001\nmin_range: 0.3\nmax_range: 3\npose: [0, 0, 1, 1, 0, 0, 0]\n")
write("probe_csv", "probe.csv", b"# probing\ncontact_x,contact_y,contact_z,force_x,force_y,"
      b"force_z,cloud\n0,0,0.2,0,0,-3,scan01.ply\n0.01,0,0.2,0,0.5,-6,scan02.png\n")
