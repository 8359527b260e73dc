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
# The standard FNV-1a 64 offset basis, and the start value of the files written before the
# data-set format 2, model format 4 and roadmap format 3.
BASIS, LEGACY_BASIS = 14695981039346656037, 1469598103934665603
PRIME, MASK = 1099511628211, (1 << 64) - 1


def fnv_bytes(data, h=BASIS):
    for b in data:
        h = ((h ^ b) * PRIME) & MASK
    return h


def fnv_words(doubles):
    h = LEGACY_BASIS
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
def roadmap(space, dim, reals, costs, objects, verts, edges, version=3):
    out = "ompl_deform_roadmap %d\nspace %d %d %s\ncosts %s\nobjects %d\n" % (
        version, dim, reals, space, costs, len(objects))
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
write("roadmap", "r2_generic_v2", roadmap(
    "RealVector", 2, 2, "generic", [], [[0.0, 0.0], [1.0, 1.0]],
    [(0, 1, 1.41, 0, 0, 1.41, 0, 0)], version=2))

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


# Short data sets: the first rows of the shipped ones, re-checksummed; version 1 over the
# reader's %.17g rendering from the legacy start value, version 2 over the rows as written.
def short_dataset(name, rows, version):
    lines = open(os.path.join(ROOT, "demos/models", name)).read().split("\n")
    header = json.loads(lines[1])
    body = ""
    for line in lines[3:3 + rows]:
        p = line.split()
        body += p[0] + "".join(" %s" % repr_g17(float(x)) for x in p[1:]) + "\n"
    basis = LEGACY_BASIS if version == 1 else BASIS
    header["checksum"] = "%016x" % fnv_bytes(body.encode(), basis)
    magic = "ompl_deform_dataset %d" % version
    return "%s\n%s\nrows %d\n%send\n" % (magic, json.dumps(header, separators=(",", ":")),
                                          rows, body)


def repr_g17(x):
    return "%.17g" % x


write("dataset", "curtain_2d_12rows.ds", short_dataset("curtain_2d.ds", 12, 1))
write("dataset", "foam_cube_3d_8rows.ds", short_dataset("foam_cube_3d.ds", 8, 1))
write("dataset", "curtain_2d_12rows_v2.ds", short_dataset("curtain_2d.ds", 12, 2))
write("dataset", "foam_cube_3d_8rows_v2.ds", short_dataset("foam_cube_3d.ds", 8, 2))


# Short models: the shipped headers with a few training rows, as model format 3 (payload
# checksum over 64-bit words from the legacy start value) or 4 (bytewise, standard basis, and a
# header checksum on line 3).
def short_model(path, rows, cholesky=False, strategy=None, version=3):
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
    if strategy == "idw":
        header["target"] = {"back_transform": "median", "scale": 1.0, "transform": "none"}
    header["rows"] = rows
    header["has_cholesky"] = cholesky
    header["payload_doubles"] = len(values)
    blob = struct.pack("<%dd" % len(values), *values)
    if version < 4:
        header["payload_checksum"] = "%016x" % fnv_words(values)
        return magic + json.dumps(header, separators=(",", ":")).encode() + b"\n" + blob + b"\nend\n"
    header["payload_checksum"] = "%016x" % fnv_bytes(blob)
    head = b"ompl_deform_gp_model 4\n" + json.dumps(header, separators=(",", ":")).encode() + b"\n"
    return head + b"header_checksum %016x\n" % fnv_bytes(head) + blob + b"\nend\n"


models = os.path.join(ROOT, "demos/models")
write("model", "curtain_2d_6rows.gpm", short_model(os.path.join(models, "curtain_2d.gpm"), 6))
write("model", "curtain_2d_4rows_gpf.gpm",
      short_model(os.path.join(models, "curtain_2d.gpm"), 4, cholesky=True))
write("model", "curtain_2d_6rows_idw.gpm",
      short_model(os.path.join(models, "curtain_2d.gpm"), 6, strategy="idw"))
write("model", "foam_cube_3d_6rows.gpm", short_model(os.path.join(models, "foam_cube_3d.gpm"), 6))
write("model", "curtain_2d_v1_5rows.gpm",
      short_model(os.path.join(ROOT, "tests/gp/data/curtain_2d_v1.gpm"), 5))
write("model", "curtain_2d_6rows_v4.gpm",
      short_model(os.path.join(models, "curtain_2d.gpm"), 6, version=4))
write("model", "curtain_2d_4rows_gpf_v4.gpm",
      short_model(os.path.join(models, "curtain_2d.gpm"), 4, cholesky=True, version=4))

# Point clouds: ASCII and binary PLY, ASCII and binary PCD (three points).
cloud = [(0.0, 0.0, 0.0), (0.1, 0.0, 0.05), (0.0, 0.2, -0.1)]
ply_head = ("ply\nformat %s 1.0\ncomment seed\nelement vertex 3\nproperty float x\n"
            "property float y\nproperty float z\nproperty uchar red\nend_header\n")
write("point_cloud", "cloud_ascii.ply",
      ply_head % "ascii" + "".join("%r %r %r 7\n" % p for p in cloud))
write("point_cloud", "cloud_binary_le.ply", (ply_head % "binary_little_endian").encode() +
      b"".join(struct.pack("<3fB", *p, 7) for p in cloud))
write("point_cloud", "cloud_binary_be.ply", (ply_head % "binary_big_endian").encode() +
      b"".join(struct.pack(">3fB", *p, 7) for p in cloud))
pcd_head = ("# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 8 2\nTYPE F F F U\n"
            "COUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA %s\n")
write("point_cloud", "cloud_ascii.pcd",
      pcd_head % "ascii" + "".join("%r %r %r 9\n" % p for p in cloud))
write("point_cloud", "cloud_binary.pcd", (pcd_head % "binary").encode() +
      b"".join(struct.pack("<ffdH", *p, 9) for p in cloud))

# Estimation files: a material estimate and two probing samples.
write("material", "foam.material.yaml",
      "format: ompl_deform-material\nversion: 1\nyoungs_modulus: 14890  # Pa\n"
      "youngs_modulus_ci95: [13170, 16610]\npoisson_ratio: 0.3\n"
      "poisson_ratio_ci95: [0.28, 0.32]\ndensity: 30\n")
samples = "ompl_deform-samples 1\n# two probes\nsamples 2\n"
for f, c in (((0, 0, -5.0), (0.05, 0.05, 0.1)), ((0, 0, -10.0), (0.02, 0.03, 0.1))):
    samples += "sample\nforce %r %r %r\ncontact %r %r %r\npoints 3\n" % (f + c)
    samples += "".join("%r %r %r\n" % p for p in cloud)
write("material", "foam_no_intervals.material.yaml",
      "format: ompl_deform-material\nversion: 1\nyoungs_modulus: 1e4\npoisson_ratio: 0.45\n"
      "density: 100\n")
write("samples", "two_probes.samples", samples)

# Maps: YAML, "@pgm", image (the target writes them as input.yaml and input.pgm).
map_yaml = ("image: input.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: %d\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n")
pixels = bytes([254, 0, 205, 254, 254, 0, 254, 205, 0, 254, 254, 254])
write("occupancy_grid", "p5_4x3", (map_yaml % 0 + "\n@pgm\n").encode() +
      b"P5\n# seed\n4 3\n255\n" + pixels)
write("occupancy_grid", "p2_4x3_negate", map_yaml % 1 + "\n@pgm\nP2\n4 3\n255\n" +
      " ".join(str(p) for p in pixels) + "\n")
write("occupancy_grid", "p5_16bit_2x2", (map_yaml % 0 + "\n@pgm\n").encode() +
      b"P5\n2 2\n65535\n" + struct.pack(">4H", 65535, 0, 30000, 65535))

# A sensor model: 0.1 m cells over 1 m (10 x 10), 180 beams, three entries.
write("sensor_model", "three_entries.sensor",
      "ompl_deform_sensor_model 1\n0.10000000000000001 0.5 180 1.5707963267948966 3\n"
      "0 0 3 1 1.5 0.80000000000000004\n12 90 0 4 0 0\n99 179 2 2 4.5 10.25\n")

# Rows files of `predict`: the first byte picks the dimension (even 2, odd 3).
write("prediction_rows", "dim2_header", "0theta_s,theta_e,l\n0.5,3.5,0.4\n\n6.0,1.0,0.9\n")
write("prediction_rows", "dim3", "1theta_s,phi_s,theta_e,phi_e,l\n0.5,0.1,3.5,-0.2,0.4\n")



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
