"""meshlabserver inserts a rib at Catmull-Clark level 1 of the layer: the selected row, followed at level 1, carries it."""

import os

import meshlab_case as mc

args = mc.arguments()
row = [mc.vertex(c, 3) for c in range(2, 9)]  # 7 vertices of row 3; 13 at level 1
section, grid = mc.section_layer_and_grid(args, set(row))
script = os.path.join(args.work, "level.mlx")
mc.write_script(script, mc.SWEEP, mc.sweep_params(InsertionLevel=1))
output = os.path.join(args.work, "level.obj")

status, log = mc.run(args, [section, grid], script, output)
mc.check(status == 0, "meshlabserver exits with 0")
vertices, faces = mc.read_obj(output)
# Level 1 of the 10 x 6 grid has 21 x 13 = 273 vertices; the 13 path vertices
# become 13 copies of the tent's 4 points.
mc.check(len(vertices) == 273 - 13 + 52, f"312 vertices (level 1 with the rib), got {len(vertices)}")
top = [v for v in vertices if v[2] > 0.2]
mc.check(len(top) == 26, f"26 vertices on the rib's top (2 per level-1 path vertex), got {len(top)}")
mc.check(all(abs(v[2] - 0.4) < 1e-5 for v in top), "the rib's top is 0.4 above the plane")
mc.check(all(abs(abs(v[1] - 3) - 0.15) < 1e-5 and 2 - 1e-5 <= v[0] <= 8 + 1e-5 for v in top),
         "the top runs along row 3 from column 2 to 8, at level 1's half steps too")
mc.check(any(abs(v[0] - 2.5) < 1e-6 for v in top), "the level-1 edge midpoints carry section copies")
mc.check(mc.euler_characteristic(vertices, faces) == 1, "the result is still one disk (Euler characteristic 1)")
