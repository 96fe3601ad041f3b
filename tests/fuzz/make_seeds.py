#!/usr/bin/env python3
"""Writes the seed corpus of every fuzz target into OUT/<target>/ (small meshes, B-splines, argv lists, call bytes)."""
import os
import random
import struct
import sys

CUBE_V = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
CUBE_F = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
QUAD_V = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
QUAD_F = [(0, 1, 2, 3)]


def grid(n):
    vs = [(i, j, 0.1 * i * j) for j in range(n + 1) for i in range(n + 1)]
    fs = [(j * (n + 1) + i, j * (n + 1) + i + 1, (j + 1) * (n + 1) + i + 1, (j + 1) * (n + 1) + i)
          for j in range(n) for i in range(n)]
    return vs, fs


def obj(vs, fs, tags=""):
    text = "".join("v %g %g %g\n" % v for v in vs)
    text += "".join("f " + " ".join(str(i + 1) for i in f) + "\n" for f in fs)
    return text + tags


def off(vs, fs, header="OFF"):
    text = "%s\n%d %d 0\n" % (header, len(vs), len(fs))
    text += "".join("%g %g %g\n" % v for v in vs)
    return text + "".join("%d %s\n" % (len(f), " ".join(map(str, f))) for f in fs)


def ply_header(fmt, vs, fs, index="int"):
    return ("ply\nformat %s 1.0\ncomment seed\nelement vertex %d\nproperty double x\n"
            "property double y\nproperty double z\nelement face %d\n"
            "property list uchar %s vertex_indices\nend_header\n" % (fmt, len(vs), len(fs), index))


def ply_ascii(vs, fs):
    text = ply_header("ascii", vs, fs)
    text += "".join("%g %g %g\n" % v for v in vs)
    return (text + "".join("%d %s\n" % (len(f), " ".join(map(str, f))) for f in fs)).encode()


def ply_binary(vs, fs, endian):
    fmt = "binary_little_endian" if endian == "<" else "binary_big_endian"
    data = ply_header(fmt, vs, fs).encode()
    for v in vs:
        data += struct.pack(endian + "3d", *v)
    for f in fs:
        data += struct.pack(endian + "B", len(f)) + struct.pack(endian + "%di" % len(f), *f)
    return data


BSPLINE_CYLINDER = """linea-bspline 1
degree 2 1
rational 1
knots_u 6 0 0 0 1 1 1
knots_v 4 0 0 1 1
control 3 2
2 0 0 1
2 0 3 1
2 2 0 0.7071067811865476
2 2 3 0.7071067811865476
0 2 0 1
0 2 3 1
"""


def bspline_bicubic(n):
    knots = [0] * 4 + [k / (n - 3) for k in range(1, n - 3)] + [1] * 4
    text = "# a bicubic patch\nlinea-bspline 1\ndegree 3 3\nrational 0\n"
    text += "knots_u %d %s\n" % (len(knots), " ".join("%g" % k for k in knots))
    text += "knots_v %d %s\n" % (len(knots), " ".join("%g" % k for k in knots))
    text += "control %d %d\n" % (n, n)
    for i in range(n):
        for j in range(n):
            text += "%g %g %g\n" % (i, j, 0.1 * (i - j) ** 2)
    return text


CLI_ARGS = [
    ["info", "mesh.obj"],
    ["refine", "in.obj", "--levels", "2", "-o", "out.obj"],
    ["sweep", "--input", "grid.obj", "--output", "rib.obj", "--class", "rib", "--directrix", "1,2,3"],
    ["sweep", "-i", "grid.obj", "-o", "c.obj", "--class", "cavity", "--directrix-curve", "0,0,0;1,1,0",
     "--snap-tolerance", "0.2", "--closed"],
    ["render", "cube.obj", "-o", "mean.png", "--map", "mean", "--levels", "2", "--size", "120x90"],
    ["render", "cube.obj", "-o", "s.png", "--map", "isophote", "--stripes", "--camera", "1,2,3"],
    ["demo", "--out", "dir"],
    ["bspline", "make", "--degree", "3", "--controls", "12,12", "--extent", "10,10", "-o", "f.bspline"],
    ["charline", "--input", "f.bspline", "--target", "4,5,0.3;6,5,0.3", "--limiting",
     "1,1,0;9,1,0;9,9,0;1,9,0;1,1,0", "--law", "arc-length", "-o", "out.bspline"],
    ["render", "--help"],
    ["apply", "m.json", "-o", "out.obj", "--refine", "2"],
    ["edit", "m.json", "-o", "n.json", "--feature", "0", "--set", "k=2", "--suppress"],
    ["history", "model.json"],
    ["--version"],
    ["nosuchcommand", "--x"],
]


def main():
    out = sys.argv[1]
    seeds = {
        "obj": {
            "cube.obj": obj(CUBE_V, CUBE_F),
            "creased_cube.obj": obj(CUBE_V, CUBE_F, "t crease 2/1/0 0 1 2.5\nt corner 1/1/0 3 10\n"),
            "hole.obj": obj(*grid(3), "t hole 0/1/0 4\nt interpolateboundary 1/0/0 2\n"),
            "quad_vt.obj": "# comment\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
                           "f 1/1/1 2/1/1 3/1/1 4/1/1\n",
        },
        "off": {"cube.off": off(CUBE_V, CUBE_F), "quad.off": off(QUAD_V, QUAD_F, "COFF"),
                "grid.off": off(*grid(2))},
        "ply": {"cube_ascii.ply": ply_ascii(CUBE_V, CUBE_F),
                "cube_le.ply": ply_binary(CUBE_V, CUBE_F, "<"),
                "quad_be.ply": ply_binary(QUAD_V, QUAD_F, ">")},
        "bspline": {"cylinder.bspline": BSPLINE_CYLINDER, "bicubic.bspline": bspline_bicubic(5)},
        "cli_args": {"args%02d" % i: "\n".join(a) for i, a in enumerate(CLI_ARGS)},
    }
    rng = random.Random(8)
    seeds["capi_calls"] = {"calls%02d" % i: bytes(rng.randrange(256) for _ in range(64 * (i + 1)))
                           for i in range(8)}
    for target, files in seeds.items():
        folder = os.path.join(out, target)
        os.makedirs(folder, exist_ok=True)
        for name, content in files.items():
            mode = "wb" if isinstance(content, bytes) else "w"
            with open(os.path.join(folder, name), mode) as f:
                f.write(content)


if __name__ == "__main__":
    main()
