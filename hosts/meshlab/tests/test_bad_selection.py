"""Bad selections and refused features: the plug-in's message in meshlabserver's output, every problem listed, no mesh written."""

import os

import meshlab_case as mc

args = mc.arguments()


def refused(name, selected, expected_lines, **values):
    """Runs the sweep filter on a bad request; meshlabserver stops the script and writes no mesh."""
    os.makedirs(os.path.join(args.work, name))
    section = os.path.join(args.work, name, "tent.ply")
    grid = os.path.join(args.work, name, "grid.ply")
    mc.write_polyline(section, mc.TENT)
    mc.write_grid(grid, selected)
    script = os.path.join(args.work, name, "sweep.mlx")
    mc.write_script(script, mc.SWEEP, mc.sweep_params(**values))
    output = os.path.join(args.work, name, "out.obj")
    status, log = mc.run(args, [section, grid], script, output)
    mc.check(status != 0, f"{name}: meshlabserver fails (status {status})")
    mc.check("Linea: the rib was not inserted" in log and "layer 'grid.ply' is unchanged" in log,
             f"{name}: the plug-in says the rib was not inserted and the layer is unchanged")
    for line in expected_lines:
        mc.check(line in log, f"{name}: the output lists '{line}'")
    mc.check("Problem with filter: " + mc.SWEEP in log, f"{name}: meshlabserver reports the filter's failure")
    mc.check(not os.path.exists(output), f"{name}: no output mesh is written")


refused("nothing_selected", set(), ["Linea: no vertex of the layer is selected"])
# A T: row 3 from column 2 to 6, and vertex (4, 4) above its middle.
refused("branching", {mc.vertex(c, 3) for c in range(2, 7)} | {mc.vertex(4, 4)},
        ["Linea: selected vertex 37 has 3 neighbours in the path (36, 38, 48): the path branches there"])
refused("two_pieces", {mc.vertex(2, 3), mc.vertex(3, 3), mc.vertex(6, 3), mc.vertex(7, 3)},
        ["Linea: the path falls into 2 separate pieces (starting at selected vertices 35, 39)"])
refused("section_is_the_surface", {mc.vertex(c, 3) for c in range(2, 7)},
        ["Linea: Section: the section must be another layer than the current one"], Section=1)
# A valid path refused by Linea's checks: both failures listed, with their codes.
refused("linea_checks", {mc.vertex(c, 3) for c in range(2, 7)},
        ["rib was not inserted (2 problems)", "Linea: k: the scale factor k is -1", "[negative_scale]",
         "Linea: alpha: ", "[alpha_not_positive]"],
        K=-1, Alpha=0)
