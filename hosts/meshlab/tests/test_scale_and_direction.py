"""Groove depth along the directrix follows Behaviour, K0/K1 and Portions by arc length; Reverse starts at the other end."""

import os

import meshlab_case as mc

args = mc.arguments()
row = [mc.vertex(c, 3) for c in range(2, 9)]  # columns 2..8: arc length 0..6
section, grid = mc.section_layer_and_grid(args, set(row))


def depths(name, **values):
    """The groove's depth under each directrix column, from a meshlabserver run."""
    script = os.path.join(args.work, name + ".mlx")
    mc.write_script(script, mc.SWEEP, mc.sweep_params(FeatureClass=1, **values))
    output = os.path.join(args.work, name + ".obj")
    status, log = mc.run(args, [section, grid], script, output)
    mc.check(status == 0, f"{name}: meshlabserver exits with 0")
    vertices, _ = mc.read_obj(output)
    return [-min(v[2] for v in vertices if abs(v[0] - c) < 1e-5) for c in range(2, 9)]


def expect(name, got, wanted):
    mc.check(all(abs(g - w) < 1e-5 for g, w in zip(got, wanted)),
             f"{name}: depths {[round(d, 4) for d in got]} are 0.4 x {[round(w / 0.4, 4) for w in wanted]}")


ramp = [0.4 * (0.5 + 0.5 * i / 6) for i in range(7)]
expect("monotone", depths("monotone", Behaviour=1, K0=0.5, K1=1), ramp)
expect("reversed", depths("reversed", Behaviour=1, K0=0.5, K1=1, Reverse="true"), ramp[::-1])
peak = [0.4 * (0.5 + 0.5 * min(i, 6 - i) / 3) for i in range(7)]
expect("mixed", depths("mixed", Behaviour=2, Portions="0:monotone:0.5:1; 3:monotone:1:0.5"), peak)
