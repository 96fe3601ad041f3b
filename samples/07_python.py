#!/usr/bin/env python3
"""Sample 07: from Python: load-refine-save, a rib with its edit and undo, a character line."""
import math
import os
import sys

import linea


def load_refine_save(input_path, output_path, level):
    with linea.Surface.from_file(input_path) as surface:
        info = surface.info()
        print("control mesh: %d vertices, %d faces, Euler characteristic %d"
              % (info.vertex_count, info.face_count, info.euler_characteristic))
        surface.refine(level)
        counts = surface.level_counts(level)
        print("level %d: %d vertices, %d faces" % (level, counts.vertex_count, counts.face_count))
        surface.write(output_path, level)
        print("wrote", output_path)


def insert_rib(output_path):
    # A flat 10 x 6 grid of unit quads; vertex (column c, row r) has index 11 r + c.
    positions = [(c, r, 0.0) for r in range(7) for c in range(11)]
    faces = [(11 * r + c, 11 * r + c + 1, 11 * r + c + 12, 11 * r + c + 11)
             for r in range(6) for c in range(10)]
    tent = [(-0.3, 0, 0), (-0.15, 0, 0.4), (0.15, 0, 0.4), (0.3, 0, 0)]
    with linea.Surface.from_arrays(positions, faces) as surface:
        rib = linea.Sweep(linea.FeatureClass.RIB, section=tent, directrix=range(35, 42))
        try:
            with surface.insert_sweep(rib) as edit:
                s = edit.summary
                print("rib: vertices %d -> %d, faces %d -> %d"
                      % (s.vertices_before, s.vertices_after, s.faces_before, s.faces_after))
                # The edit applied to our own lists gives Linea's control mesh.
                mine = edit.apply([list(p) for p in positions], [list(f) for f in faces])
        except linea.InvalidArgumentError as error:
            for d in error.diagnostics:
                print("refused: %s: %s" % (d.parameter, d.message))
            raise
        theirs = ([list(map(float, p)) for p in surface.positions()], surface.faces())
        print("edit applied to our own arrays matches:", mine == theirs)
        print("control mesh height %.6f" % max(p[2] for p in surface.positions()))
        # The surface keeps its history: the rib can be undone and redone.
        print("history:", ", ".join("%s %s" % (e.feature_class.name, e.state.name)
                                    for e in surface.history))
        surface.undo()
        print("undo gives back the grid:",
              [list(map(float, p)) for p in surface.positions()] == [list(p) for p in positions])
        surface.redo()
        surface.write(output_path)
        print("wrote", output_path)


def character_line(output_path):
    n, extent, radius = 12, 10.0, 3.5
    net = [(extent * i / (n - 1), extent * j / (n - 1), 0.0) for i in range(n) for j in range(n)]
    circle = [(5 + radius * math.cos(2 * math.pi * k / 48), 5 + radius * math.sin(2 * math.pi * k / 48),
               0.0) for k in range(48)]
    circle.append(circle[0])  # a limiting line is closed: its last point repeats the first
    with linea.BSpline.create(3, 3, n, n, net) as surface:
        report = surface.apply_character_line(linea.CharacterLine(
            target=[(4, 5, 0.3), (5, 5, 0.3), (6, 5, 0.3)], limiting=circle, target_points=5,
            knots_auto=False))
        print("target deviation %.3g, %d free nodes" % (report.target_relative_deviation,
                                                       report.free_nodes))
        print("height at the centre: %.6f" % surface.evaluate(0.5, 0.5).position[2])
        surface.write(output_path)
        print("wrote", output_path)


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: 07_python.py INPUT.obj OUTPUT_DIR")
    input_path, out = sys.argv[1], sys.argv[2]
    print("Linea %s from %s (numpy arrays: %s)" % (linea.version(), linea.library_path,
                                                   linea.HAVE_NUMPY))
    load_refine_save(input_path, os.path.join(out, "07_refined.obj"), 2)
    insert_rib(os.path.join(out, "07_rib.obj"))
    character_line(os.path.join(out, "07_charline.bspline"))


if __name__ == "__main__":
    main()
