"""A loop of selected vertices is a closed directrix, and a layer of bare vertices a section: a ring rib round one quad."""

import os

import meshlab_case as mc

args = mc.arguments()
ring = [mc.vertex(2, 3), mc.vertex(3, 3), mc.vertex(3, 4), mc.vertex(2, 4)]  # 35, 36, 47, 46 of the sweep docs
grid = os.path.join(args.work, "grid.ply")
mc.write_grid(grid, set(ring))
# A small tent as three bare vertices, no edges: read in vertex order.
section = os.path.join(args.work, "points.ply")
with open(section, "w") as out:
    out.write("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n")
    out.write("end_header\n-0.2 0 0\n0 0 0.2\n0.2 0 0\n")
script = os.path.join(args.work, "ring.mlx")
mc.write_script(script, mc.SWEEP, mc.sweep_params())
output = os.path.join(args.work, "ring.obj")

status, log = mc.run(args, [section, grid], script, output)
mc.check(status == 0, "meshlabserver exits with 0")
mc.check("Linea: inserted a rib into 'grid.ply': 77 -> 85 vertices" in log,
         "the plug-in logs the ring: 4 directrix vertices become 4 x 3 section points")
vertices, faces = mc.read_obj(output)
mc.check(len(vertices) == 85, f"85 vertices, got {len(vertices)}")
top = sorted(v for v in vertices if v[2] > 1e-6)
corners = sorted(mc.grid_positions()[i] for i in ring)
mc.check(len(top) == 4 and all(mc.near(t, (c[0], c[1], 0.2)) for t, c in zip(top, corners)),
         "the ring's crest is 0.2 above each of the 4 selected corners (the section's middle point)")
kept = [p for i, p in enumerate(mc.grid_positions()) if i not in ring]
mc.check(all(any(mc.near(p, v, 1e-6) for v in vertices) for p in kept), "the 73 other grid vertices stay")
# A closed rib on a disk leaves a disk: no end to close, no hole opened.
mc.check(mc.euler_characteristic(vertices, faces) == 1, "the result is still one disk (Euler characteristic 1)")
