"""What every meshlabserver test of the plug-in shares: input meshes, the .mlx script, the run, the OBJ read back."""

import argparse
import os
import shutil
import subprocess

# The flat grid of the sweep docs: NX x NY unit quads in z = 0, vertex (column c, row r) = (NX + 1) r + c.
NX, NY = 10, 6
# A tent 0.6 wide and 0.4 high, drawn in the xz plane.
TENT = [(-0.3, 0, 0), (-0.15, 0, 0.4), (0.15, 0, 0.4), (0.3, 0, 0)]
# vcg's selection bit in a PLY vertex `flags` property.
SELECTED = 32

SWEEP = "Linea: Insert Sweep Feature"
PATTERN = "Linea: Insert Sweep Pattern"


def arguments():
    parser = argparse.ArgumentParser()
    parser.add_argument("--server", required=True, help="meshlabserver of the staged tree")
    parser.add_argument("--xvfb-run", required=True)
    parser.add_argument("--work", required=True, help="folder for this test's files")
    args = parser.parse_args()
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    return args


def vertex(c, r):
    return (NX + 1) * r + c


def grid_positions():
    return [(float(c), float(r), 0.0) for r in range(NY + 1) for c in range(NX + 1)]


def write_grid(path, selected=()):
    """An ASCII PLY of the grid's quads (counter-clockwise seen from +z), `selected` vertices flagged."""
    positions = grid_positions()
    quads = [(vertex(c, r), vertex(c + 1, r), vertex(c + 1, r + 1), vertex(c, r + 1))
             for r in range(NY) for c in range(NX)]
    with open(path, "w") as out:
        out.write("ply\nformat ascii 1.0\n")
        out.write(f"element vertex {len(positions)}\nproperty float x\nproperty float y\nproperty float z\n")
        out.write("property int flags\n")
        out.write(f"element face {len(quads)}\nproperty list uchar int vertex_indices\nend_header\n")
        for i, (x, y, z) in enumerate(positions):
            out.write(f"{x} {y} {z} {SELECTED if i in selected else 0}\n")
        for q in quads:
            out.write("4 " + " ".join(map(str, q)) + "\n")


def write_polyline(path, points):
    """An ASCII PLY of a polyline: its points and one edge element per segment."""
    with open(path, "w") as out:
        out.write("ply\nformat ascii 1.0\n")
        out.write(f"element vertex {len(points)}\nproperty float x\nproperty float y\nproperty float z\n")
        out.write(f"element edge {len(points) - 1}\nproperty int vertex1\nproperty int vertex2\nend_header\n")
        for p in points:
            out.write("{} {} {}\n".format(*p))
        for i in range(len(points) - 1):
            out.write(f"{i} {i + 1}\n")


def param(kind, name, value):
    """One <Param> of an .mlx script; enums carry their cardinality as MeshLab's reader wants."""
    if kind == "RichPoint3f":
        return f'  <Param type="RichPoint3f" name="{name}" x="{value[0]}" y="{value[1]}" z="{value[2]}"/>'
    if kind == "RichEnum":
        index, names = value
        values = " ".join(f'enum_val{i}="{n}"' for i, n in enumerate(names))
        return (f'  <Param type="RichEnum" name="{name}" value="{index}" '
                f'enum_cardinality="{len(names)}" {values}/>')
    return f'  <Param type="{kind}" name="{name}" value="{value}"/>'


def write_script(path, filter_name, params):
    with open(path, "w") as out:
        out.write("<!DOCTYPE FilterScript>\n<FilterScript>\n")
        out.write(f' <filter name="{filter_name}">\n')
        for p in params:
            out.write(param(*p) + "\n")
        out.write(" </filter>\n</FilterScript>\n")


def run(args, inputs, script, output):
    """Runs meshlabserver headless: the last input is the current layer. Returns (exit status, its output)."""
    command = [args.xvfb_run, "-a", args.server]
    for path in inputs:
        command += ["-i", path]
    command += ["-o", output, "-s", script]
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          errors="replace", timeout=300)
    print(done.stdout)
    return done.returncode, done.stdout


def read_obj(path):
    """Vertices (x, y, z) and faces (vertex index tuples, 0-based) of an OBJ file."""
    vertices, faces = [], []
    with open(path) as obj:
        for line in obj:
            fields = line.split()
            if not fields:
                continue
            if fields[0] == "v":
                vertices.append(tuple(float(x) for x in fields[1:4]))
            elif fields[0] == "f":
                faces.append(tuple(int(f.split("/")[0]) - 1 for f in fields[1:]))
    return vertices, faces


def euler_characteristic(vertices, faces):
    edges = {tuple(sorted((f[i], f[(i + 1) % len(f)]))) for f in faces for i in range(len(f))}
    used = {v for f in faces for v in f}
    return len(used) - len(edges) + len(faces)


def near(a, b, tolerance=1e-5):
    return all(abs(x - y) <= tolerance for x, y in zip(a, b))


def check(condition, what):
    if not condition:
        raise SystemExit("FAILED: " + what)
    print("ok:", what)


def section_layer_and_grid(args, selected):
    """Writes the section (layer 0) and the grid (layer 1, the current one); returns both paths."""
    section = os.path.join(args.work, "tent.ply")
    grid = os.path.join(args.work, "grid.ply")
    write_polyline(section, TENT)
    write_grid(grid, selected)
    return section, grid


# Every parameter of the filters, in the order they declare them, with their defaults:
# meshlabserver 2020.09 asserts that a script lists them all, in that order.
SWEEP_DEFAULTS = [
    ("RichMesh", "Section", 0),
    ("RichEnum", "FeatureClass", (0, ["Rib", "Groove", "Bump", "Cavity"])),
    ("RichEnum", "Behaviour", (0, ["Constant", "Monotone", "Mixed"])),
    ("RichFloat", "K", 1),
    ("RichFloat", "K0", 1),
    ("RichFloat", "K1", 1),
    ("RichString", "Portions", ""),
    ("RichFloat", "Alpha", 1),
    ("RichEnum", "SectionKind", (0, ["Polyline", "Cubic B-spline"])),
    ("RichBool", "ScaleWidth", "true"),
    ("RichBool", "ScaleHeight", "true"),
    ("RichBool", "Reverse", "false"),
    ("RichInt", "InsertionLevel", 0),
    ("RichFloat", "Crease", 0),
    ("RichInt", "RefineLevels", 0),
]
PATTERN_DEFAULTS = [
    ("RichEnum", "PatternKind", (0, ["Translation", "Rotation"])),
    ("RichInt", "Count", 2),
    ("RichPoint3f", "Step", (1, 0, 0)),
    ("RichPoint3f", "AxisPoint", (0, 0, 0)),
    ("RichPoint3f", "AxisDirection", (0, 0, 1)),
    ("RichFloat", "Angle", 90),
]


def params(defaults, **values):
    """The defaults with some values replaced (an enum by its index)."""
    result = []
    for kind, name, default in defaults:
        if name in values:
            value = values.pop(name)
            default = (value, default[1]) if kind == "RichEnum" else value
        result.append((kind, name, default))
    if values:
        raise KeyError(f"no such parameter: {sorted(values)}")
    return result


def sweep_params(**values):
    return params(SWEEP_DEFAULTS, **values)


def pattern_params(**values):
    sweep = {k: v for k, v in values.items() if k in {n for _, n, _ in SWEEP_DEFAULTS}}
    pattern = {k: v for k, v in values.items() if k not in sweep}
    return params(SWEEP_DEFAULTS, **sweep) + params(PATTERN_DEFAULTS, **pattern)
