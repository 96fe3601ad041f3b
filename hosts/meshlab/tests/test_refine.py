"""RefineLevels adds a layer with Catmull-Clark level 1 of the ribbed grid: its counts, a smoothed rib, a flat far field."""

import os
import re

import meshlab_case as mc

args = mc.arguments()
row = [mc.vertex(c, 3) for c in range(2, 9)]
section, grid = mc.section_layer_and_grid(args, set(row))
script = os.path.join(args.work, "refine.mlx")
mc.write_script(script, mc.SWEEP, mc.sweep_params(RefineLevels=1))
output = os.path.join(args.work, "refined.obj")

status, log = mc.run(args, [section, grid], script, output)
mc.check(status == 0, "meshlabserver exits with 0")
added = re.search(r"Linea: added layer 'grid.ply level 1' \(Catmull-Clark level 1: (\d+) vertices, (\d+) quads\)", log)
mc.check(added is not None, "the plug-in logs the refined layer")
vertices, faces = mc.read_obj(output)  # -o saves the current layer: the refined one
# The ribbed control mesh is a disk of 98 vertices and 84 polygons, so 98 + 84 - 1 = 181 edges;
# level 1 has a vertex per control vertex, edge and face.
mc.check(len(vertices) == 98 + 181 + 84 == int(added.group(1)), f"363 vertices at level 1, got {len(vertices)}")
mc.check(len(faces) == 2 * int(added.group(2)), "every level-1 quad is two triangles in the layer")
mc.check(max(v[2] for v in vertices) < 0.4 + 1e-5, "nothing rises above the tent's 0.4")
# Only points averaged from the flat top alone stay at 0.4: the face points of its 6 quads and the
# points of the 5 edges across it, all on the centre line; the 14 top corners are smoothed down.
at_top = sorted(v for v in vertices if v[2] > 0.4 - 1e-5)
mc.check(len(at_top) == 11 and all(mc.near(v, (2.5 + 0.5 * i, 3, 0.4)) for i, v in enumerate(at_top)),
         f"the points at 0.4 are the 11 on the rib's centre line from x = 2.5 to 7.5, got {len(at_top)}")
mc.check(all(abs(v[2]) < 1e-6 for v in vertices if abs(v[1] - 3) > 1.5),
         "the grid stays flat away from the rib")
corners = [(0, 0, 0), (10, 0, 0), (0, 6, 0), (10, 6, 0)]
mc.check(all(any(mc.near(c, v, 1e-6) for v in vertices) for c in corners), "the grid's corners stay where they were")
mc.check(mc.euler_characteristic(vertices, faces) == 1, "the refined layer is one disk (Euler characteristic 1)")
