"""BSpline from Python: arrays and files, evaluation, character lines with their report."""
import math

import pytest

import linea

from conftest import plain

N, EXTENT, RADIUS = 12, 10.0, 3.5


def flat_net(n=N, extent=EXTENT):
    return [[extent * i / (n - 1), extent * j / (n - 1), 0.0] for i in range(n) for j in range(n)]


def circle(cx, cy, r, count=48):
    points = [[cx + r * math.cos(2 * math.pi * k / count), cy + r * math.sin(2 * math.pi * k / count),
               0.0] for k in range(count)]
    return points + [points[0]]


def test_create_evaluate_and_counts():
    with linea.BSpline.create(3, 3, 4, 4, flat_net(4, 3.0)) as surface:
        assert surface.counts == linea.BSplineCounts(3, 3, 4, 4)
        # One cubic Bezier patch over a uniform net: the identity map scaled by 3.
        point = surface.evaluate(0.25, 0.75)
        assert plain(point.position) == pytest.approx([0.75, 2.25, 0.0], abs=1e-12)
        assert plain(point.du) == pytest.approx([3, 0, 0], abs=1e-12)
        assert plain(point.normal) == pytest.approx([0, 0, 1], abs=1e-12)
        assert point.gaussian == pytest.approx(0.0, abs=1e-12)
        assert point.mean == pytest.approx(0.0, abs=1e-12)
        assert plain(surface.control_points()) == flat_net(4, 3.0)


def test_a_rational_cylinder_patch_has_its_curvature():
    # A quarter circle of radius 1 in x-z (degree 2 NURBS) swept linearly along y.
    s = math.sqrt(0.5)
    arc = [([1.0, 0.0], 1.0), ([1.0, 1.0], s), ([0.0, 1.0], 1.0)]
    points, weights = [], []
    for (x, z), w in arc:
        for y in (0.0, 1.0):
            points.append([x, y, z])
            weights.append(w)
    with linea.BSpline.create(2, 1, 3, 2, points, weights=weights) as cylinder:
        point = cylinder.evaluate(0.3, 0.5)
        x, _, z = plain(point.position)
        assert math.hypot(x, z) == pytest.approx(1.0, abs=1e-12)
        assert point.gaussian == pytest.approx(0.0, abs=1e-9)
        assert abs(point.mean) == pytest.approx(0.5, abs=1e-9)


def test_files_round_trip_bit_identically(tmp_path):
    path = tmp_path / "net.bspline"
    bent = [[x, y, 0.1 * math.sin(x + 2 * y)] for x, y, _ in flat_net(6, 2.0)]
    with linea.BSpline.create(3, 3, 6, 6, bent) as surface:
        surface.write(path)
        surface.write(tmp_path / "net.igs")
        surface.write(tmp_path / "net.obj", samples=5)
        with linea.BSpline.from_file(path) as again:
            assert plain(again.control_points()) == plain(surface.control_points())
    assert (tmp_path / "net.igs").read_text().count("128,") >= 1
    assert sum(1 for line in (tmp_path / "net.obj").read_text().splitlines()
               if line.startswith("v ")) == 25
    with linea.BSpline.from_file(path) as copy:
        with copy.clone() as clone:
            assert clone.counts == copy.counts


def test_a_character_line_lifts_the_patch_inside_the_limiting_line():
    with linea.BSpline.create(3, 3, N, N, flat_net()) as surface:
        before = plain(surface.control_points())
        report = surface.apply_character_line(linea.CharacterLine(
            target=[[4, 5, 0.3], [5, 5, 0.3], [6, 5, 0.3]], limiting=circle(5, 5, RADIUS),
            target_points=5, knots_auto=False))
        assert report.target_relative_deviation < 1e-3
        assert report.target_constraints == 5 and report.limiting_constraints > 0
        assert report.knots_added == 0 and report.free_nodes > 0
        assert report.gaussian_min <= report.gaussian_max
        assert linea.CharlineStop(report.stop_reason) in linea.CharlineStop
        # The surface carries the target line.
        assert surface.evaluate(0.5, 0.5).position[2] == pytest.approx(0.3, abs=1e-6)
        after = plain(surface.control_points())
        assert len(after) == len(before)
        # Control points far outside the limiting circle keep their place.
        for b, a in zip(before, after):
            if math.hypot(b[0] - 5, b[1] - 5) > RADIUS + 3 * EXTENT / (N - 1):
                assert a == b


def test_bad_character_lines_raise_and_change_nothing():
    with linea.BSpline.create(3, 3, N, N, flat_net()) as surface:
        before = plain(surface.control_points())
        open_line = circle(5, 5, RADIUS)[:-1]
        with pytest.raises(linea.InvalidArgumentError, match="closed"):
            surface.apply_character_line(linea.CharacterLine(
                target=[[4, 5, 0.3], [6, 5, 0.3]], limiting=open_line))
        with pytest.raises(linea.InvalidArgumentError, match="limiting"):
            surface.apply_character_line(linea.CharacterLine(
                target=[[4, 5, 0.3], [6, 5, 0.3]], limiting=None))
        with pytest.raises(linea.InvalidArgumentError, match="law"):
            linea.CharacterLine(target=[[4, 5, 0.3]], limiting=open_line, law=7).to_c()
        with pytest.raises(linea.InvalidArgumentError, match="speed"):
            linea.CharacterLine(target=[[4, 5, 0.3]], limiting=open_line, speed=1)
        assert plain(surface.control_points()) == before


def test_bad_bsplines_raise_with_the_parameter_named():
    with pytest.raises(linea.InvalidArgumentError, match="degree_u"):
        linea.BSpline.create(0, 3, 4, 4, flat_net(4))
    with pytest.raises(linea.InvalidArgumentError, match="count_u"):
        linea.BSpline.create(3, 3, 3, 4, flat_net(4)[:12])
    with pytest.raises(linea.FileError):
        linea.BSpline.from_file("/nonexistent/net.bspline")
    with linea.BSpline.create(3, 3, 4, 4, flat_net(4, 3.0)) as surface:
        with pytest.raises(linea.OutOfRangeError):
            surface.evaluate(1.5, 0.5)
