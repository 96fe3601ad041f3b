"""meshlabserver inserts a rib along the selected row of the grid: the tent's height above the plane, the rest untouched."""

import os

import meshlab_case as mc

args = mc.arguments()
row = [mc.vertex(c, 3) for c in range(2, 9)]  # the directrix 35..41 of docs/sweep-features.md
section, grid = mc.section_layer_and_grid(args, set(row))
script = os.path.join(args.work, "rib.mlx")
mc.write_script(script, mc.SWEEP, mc.sweep_params())
output = os.path.join(args.work, "rib.obj")

status, log = mc.run(args, [section, grid], script, output)
mc.check(status == 0, "meshlabserver exits with 0")
mc.check("Linea: inserted a rib into 'grid.ply': 77 -> 98 vertices, 60 -> 84 polygons" in log,
         "the plug-in logs the insertion, the 60 quads rebuilt from the triangles' faux edges")
vertices, faces = mc.read_obj(output)
mc.check(len(vertices) == 98, f"98 vertices (7 directrix vertices become 7 x 4 section points), got {len(vertices)}")

top = [v for v in vertices if v[2] > 0.2]
mc.check(len(top) == 14, f"14 vertices on the rib's top (2 per directrix vertex), got {len(top)}")
mc.check(all(abs(v[2] - 0.4) < 1e-5 for v in top), "the rib's top is 0.4 above the plane")
mc.check(all(abs(abs(v[1] - 3) - 0.15) < 1e-5 and 2 - 1e-5 <= v[0] <= 8 + 1e-5 for v in top),
         "the top runs along row 3, 0.15 either side, from column 2 to 8")
feet = [v for v in vertices if abs(v[2]) < 1e-6 and abs(abs(v[1] - 3) - 0.3) < 1e-5 and 2 - 1e-5 <= v[0] <= 8 + 1e-5]
mc.check(len(feet) == 14, f"the section's ends are on the plane 0.3 either side of the row, got {len(feet)}")
mc.check(min(v[2] for v in vertices) > -1e-6, "nothing goes below the plane")

kept = [p for i, p in enumerate(mc.grid_positions()) if i not in row]
mc.check(all(any(mc.near(p, v, 1e-6) for v in vertices) for p in kept),
         "the 70 vertices away from the directrix keep their positions")
mc.check(not any(mc.near((c, 3.0, 0.0), v, 1e-6) for c in range(2, 9) for v in vertices),
         "the directrix vertices are gone")
mc.check(mc.euler_characteristic(vertices, faces) == 1, "the result is still one disk (Euler characteristic 1)")
