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


def closest_parameters(surface, point, start=(0.5, 0.5)):
    """(u, v) of the surface point closest to `point`, by Gauss-Newton from `start`."""
    u, v = start
    for _ in range(50):
        s = surface.evaluate(u, v)
        r = [p - q for p, q in zip(point, plain(s.position))]
        du, dv = plain(s.du), plain(s.dv)
        a = sum(x * x for x in du)
        b = sum(x * y for x, y in zip(du, dv))
        c = sum(y * y for y in dv)
        g = sum(x * y for x, y in zip(du, r)), sum(x * y for x, y in zip(dv, r))
        det = a * c - b * b
        step_u, step_v = (c * g[0] - b * g[1]) / det, (a * g[1] - b * g[0]) / det
        u, v = min(max(u + step_u, 0.0), 1.0), min(max(v + step_v, 0.0), 1.0)
        if abs(step_u) + abs(step_v) < 1e-14:
            break
    return u, v


def distance_to_surface(surface, point):
    u, v = closest_parameters(surface, point, (point[0] / EXTENT, point[1] / EXTENT))
    return math.dist(plain(surface.evaluate(u, v).position), point)


def test_two_target_lines_are_both_met_and_each_is_reported():
    first = [[4, 4, 0.3], [5, 4, 0.3], [6, 4, 0.3]]
    second = [[4, 6, 0.2], [5, 6, 0.2], [6, 6, 0.2]]
    with linea.BSpline.create(3, 3, N, N, flat_net()) as surface:
        report = surface.apply_character_line(linea.CharacterLine(
            target=first, limiting=circle(5, 5, RADIUS), targets=[second], target_points=5,
            knots_auto=False))
        # Every point of both targets lies on the deformed surface.
        for point in first + second:
            assert distance_to_surface(surface, point) < 1e-6
    assert report.line_count == 3 and len(report.lines) == 3  # two targets, one limiting
    first_line, second_line, limiting_line = report.lines
    assert first_line.relative_deviation < 1e-6 and second_line.relative_deviation < 1e-6
    assert report.target_relative_deviation == max(first_line.relative_deviation,
                                                   second_line.relative_deviation)
    assert report.limiting_relative_deviation == limiting_line.relative_deviation
    assert first_line.position_constraints == second_line.position_constraints == 5
    assert first_line.tangency_constraints == 0
    assert report.target_constraints == 10
    assert limiting_line.position_constraints == report.limiting_constraints


def test_a_target_with_its_own_initial_line():
    # The second target is reached from the surface line half a unit beside it.
    second = [[4, 6, 0.2], [6, 6, 0.2]]
    start = [[4, 6.5, 0.0], [6, 6.5, 0.0]]
    with linea.BSpline.create(3, 3, N, N, flat_net()) as surface:
        u, v = closest_parameters(surface, [5, 6.5, 0.0])
        report = surface.apply_character_line(linea.CharacterLine(
            target=[[4, 4, 0.3], [6, 4, 0.3]], limiting=circle(5, 5, RADIUS),
            targets=[linea.CharacterLine.Target(second, initial=start)], target_points=3,
            knots_auto=False))
        # The surface point that was (5, 6.5, 0), the initial line's midpoint, now
        # carries the target's midpoint.
        assert plain(surface.evaluate(u, v).position) == pytest.approx([5, 6, 0.2], abs=1e-6)
    assert report.lines[1].relative_deviation < 1e-6


def test_an_accuracy_sets_the_point_count_of_a_curved_target():
    arc = [[5 + 2 * math.cos(a), 5 + 2 * math.sin(a), 0.3]
           for a in (math.pi * (0.2 + 0.6 * k / 16) for k in range(17))]

    def points_for(accuracy):
        with linea.BSpline.create(3, 3, N, N, flat_net()) as surface:
            report = surface.apply_character_line(linea.CharacterLine(
                target=arc, limiting=circle(5, 5, RADIUS), accuracy=accuracy,
                adaptive_epsilon=0, knots_auto=True))
            return report.lines[0].position_constraints

    coarse, fine = points_for(1e-2), points_for(1e-4)
    assert 2 <= coarse < fine


def test_sliding_points_still_put_the_target_on_the_surface():
    with linea.BSpline.create(3, 3, N, N, flat_net()) as surface:
        report = surface.apply_character_line(linea.CharacterLine(
            target=[[4, 5, 0.3], [5, 5, 0.3], [6, 5, 0.3]], limiting=circle(5, 5, RADIUS),
            target_points=5, knots_auto=False, sliding=True))
        diagonal = math.hypot(EXTENT, EXTENT)
        for point in ([4, 5, 0.3], [5, 5, 0.3], [6, 5, 0.3]):
            assert distance_to_surface(surface, point) < 1e-3 * diagonal
    assert report.lines[0].relative_deviation < 1e-3
    assert report.lines[0].position_constraints == 5


def test_a_twist_turns_the_tangent_plane_along_the_target():
    with linea.BSpline.create(3, 3, N, N, flat_net()) as surface:
        report = surface.apply_character_line(linea.CharacterLine(
            target=[[4, 5, 0.3], [5, 5, 0.3], [6, 5, 0.3]], limiting=circle(5, 5, RADIUS),
            target_points=5, tangency=linea.CharlineTangency.TARGET, twist=(20, 20)))
        normal = plain(surface.evaluate(0.5, 0.5).normal)
    assert report.lines[0].tangency_constraints > 0
    # The normal turned about the target's tangent (x) towards tangent x normal = -y.
    assert normal[0] == pytest.approx(0.0, abs=1e-3)
    assert math.degrees(math.atan2(-normal[1], normal[2])) == pytest.approx(20, abs=0.5)


def test_the_new_fields_reach_the_params_and_bad_ones_are_named():
    line = linea.CharacterLine(target=[[4, 5, 0.3], [6, 5, 0.3]], limiting=circle(5, 5, RADIUS),
                               targets=[[[4, 6, 0.2], [6, 6, 0.2]]], sliding=True,
                               accuracy=1e-3, twist=(5, -5), tangency=linea.CharlineTangency.TARGET)
    params, _ = line.to_c()
    assert params.sliding == 1 and params.target_accuracy == 1e-3
    assert (params.twist_start, params.twist_end) == (5.0, -5.0)
    assert params.extra_target_count == 1 and params.extra_targets[0].count == 2
    assert params.extra_targets[0].points[3] == 6.0
    with pytest.raises(linea.InvalidArgumentError, match="twist"):
        linea.CharacterLine(target=[[4, 5, 0.3]], limiting=circle(5, 5, RADIUS), twist=5)
    with pytest.raises(linea.InvalidArgumentError, match="target_accuracy"):
        linea.CharacterLine(target=[[4, 5, 0.3]], limiting=circle(5, 5, RADIUS),
                            accuracy="fine").to_c()
    with pytest.raises(linea.InvalidArgumentError, match=r"targets\[0\]"):
        linea.CharacterLine(target=[[4, 5, 0.3]], limiting=circle(5, 5, RADIUS),
                            targets=[[[4, 6]]]).to_c()
    with linea.BSpline.create(3, 3, N, N, flat_net()) as surface:
        before = plain(surface.control_points())
        with pytest.raises(linea.InvalidArgumentError, match=r"extra_targets\[0\]"):
            surface.apply_character_line(linea.CharacterLine(
                target=[[4, 5, 0.3], [6, 5, 0.3]], limiting=circle(5, 5, RADIUS),
                targets=[[[4, 6, 0.2]]]))
        with pytest.raises(linea.InvalidArgumentError, match="twist"):
            surface.apply_character_line(linea.CharacterLine(
                target=[[4, 5, 0.3], [6, 5, 0.3]], limiting=circle(5, 5, RADIUS), twist=(95, 0),
                tangency=linea.CharlineTangency.TARGET))
        assert plain(surface.control_points()) == before
