"""meshlabserver inserts patterns of two bumps, translated and turned: the second is the first moved, the rest untouched."""

import os

import meshlab_case as mc

args = mc.arguments()
path = [mc.vertex(c, 3) for c in (1, 2, 3)]
section, grid = mc.section_layer_and_grid(args, set(path))
script = os.path.join(args.work, "pattern.mlx")
mc.write_script(script, mc.PATTERN, mc.pattern_params(FeatureClass=2, Count=2, Step=(5, 0, 0)))
output = os.path.join(args.work, "pattern.obj")

status, log = mc.run(args, [section, grid], script, output)
mc.check(status == 0, "meshlabserver exits with 0")
mc.check("Linea: inserted 2 bumps into 'grid.ply'" in log, "the plug-in logs the pattern")
vertices, faces = mc.read_obj(output)
mc.check(len(vertices) == 83, f"83 vertices (each bump cuts its middle vertex into 4 section points), got {len(vertices)}")

raised = [v for v in vertices if v[2] > 1e-6]
first = sorted(v for v in raised if v[0] < 4.5)
second = sorted(v for v in raised if v[0] > 4.5)
mc.check(len(first) > 0 and len(first) == len(second), f"two bumps of {len(first)} raised vertices each")
mc.check(all(1 - 1e-5 <= v[0] <= 3 + 1e-5 for v in first), "the first bump stays over its path, columns 1 to 3")
mc.check(all(mc.near((a[0] + 5, a[1], a[2]), b) for a, b in zip(first, second)),
         "the second bump is the first moved by the step (5, 0, 0)")
mc.check(abs(max(v[2] for v in raised) - 0.4) < 1e-5, "each bump reaches the tent's height, 0.4, in its middle")

moved = {mc.vertex(2, 3), mc.vertex(7, 3)}  # the middle vertices, cut by the bumps
kept = [p for i, p in enumerate(mc.grid_positions()) if i not in moved]
mc.check(all(any(mc.near(p, v, 1e-6) for v in vertices) for p in kept),
         "every other grid vertex keeps its position (the bumps' ends included)")
mc.check(mc.euler_characteristic(vertices, faces) == 1, "the result is still one disk (Euler characteristic 1)")

# A half turn about the vertical axis through the grid's centre (5, 3): the copy lands on columns 7 to 9.
script = os.path.join(args.work, "turned.mlx")
mc.write_script(script, mc.PATTERN, mc.pattern_params(FeatureClass=2, PatternKind=1, Count=2,
                                                      AxisPoint=(5, 3, 0), AxisDirection=(0, 0, 1), Angle=180))
output = os.path.join(args.work, "turned.obj")
status, log = mc.run(args, [section, grid], script, output)
mc.check(status == 0, "rotation: meshlabserver exits with 0")
vertices, faces = mc.read_obj(output)
raised = sorted(v for v in vertices if v[2] > 1e-6)
turned = sorted((10 - v[0], 6 - v[1], v[2]) for v in raised if v[0] < 5)
mc.check(len(vertices) == 83 and len(raised) == 4, f"rotation: two bumps, 83 vertices, got {len(vertices)}")
mc.check(all(mc.near(a, b) for a, b in zip(turned, [v for v in raised if v[0] > 5])),
         "rotation: the second bump is the first turned by half a turn about (5, 3)")
