"""Interrogation from Python: principal curvatures, fields, light lines, deviation, pictures."""
import math

import pytest

import linea

from conftest import grid, plain


def uv_sphere(rings, segments, radius=1.0):
    """A UV sphere about the origin: rings x segments, triangle fans at the poles, outward
    (as tests/support/test_meshes.h). Returns (positions, faces)."""
    positions = [[0.0, 0.0, -radius]]
    for r in range(1, rings):
        phi = math.pi * r / rings - math.pi / 2
        for s in range(segments):
            t = 2 * math.pi * s / segments
            positions.append([radius * math.cos(phi) * math.cos(t),
                              radius * math.cos(phi) * math.sin(t), radius * math.sin(phi)])
    positions.append([0.0, 0.0, radius])
    top = len(positions) - 1

    def ring(r, s):
        return 1 + (r - 1) * segments + s % segments

    faces = []
    for s in range(segments):
        faces.append([0, ring(1, s + 1), ring(1, s)])
        faces.append([top, ring(rings - 1, s), ring(rings - 1, s + 1)])
        for r in range(1, rings - 1):
            faces.append([ring(r, s), ring(r, s + 1), ring(r + 1, s + 1), ring(r + 1, s)])
    return positions, faces


def sphere_octant(r):
    """The octant x, y, z >= 0 of the sphere of radius r, exact (rational biquadratic,
    as tests/support/capi_bsplines.h): u from the equator to the pole, v from the x axis
    to the y axis; du x dv points inwards."""
    s = math.sqrt(0.5)
    profile = [(r, 0.0), (r, r), (0.0, r)]
    circle = [(1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
    w = [1.0, s, 1.0]
    points, weights = [], []
    for i in range(3):
        for j in range(3):
            points.append([profile[i][0] * circle[j][0], profile[i][0] * circle[j][1],
                           profile[i][1]])
            weights.append(w[i] * w[j])
    return linea.BSpline.create(2, 2, 3, 3, points, weights=weights)


def flat_patch(size=3.0, height=0.0):
    """A cubic Bezier patch on the plane z = height, over [0, size]^2."""
    net = [[size * i / 3, size * j / 3, height] for i in range(4) for j in range(4)]
    return linea.BSpline.create(3, 3, 4, 4, net)


def norm(p):
    return math.sqrt(sum(c * c for c in p))


def polar_angle(p):
    return math.acos(p[2] / norm(p))


@pytest.fixture(scope="module")
def sphere():
    positions, faces = uv_sphere(16, 32, radius=2.0)
    with linea.Surface.from_arrays(positions, faces) as surface:
        surface.refine(2)
        yield surface


def test_principal_curvatures_of_a_refined_sphere_are_minus_one_over_the_radius(sphere):
    points, _ = sphere.limit_points(2)
    principal = sphere.principal_curvatures(2)
    n = sphere.level_counts(2).vertex_count
    assert len(principal.k1) == len(principal.k2) == len(principal.direction1) == n
    gaussian, mean = sphere.curvature(2)
    checked = 0
    for p, k1, k2, d1, d2, g, h in zip(plain(points), plain(principal.k1), plain(principal.k2),
                                       plain(principal.direction1), plain(principal.direction2),
                                       plain(gaussian), plain(mean)):
        # k1 >= k2, K = k1 k2, H = (k1 + k2) / 2, orthonormal directions: everywhere.
        assert k1 >= k2
        assert k1 * k2 == pytest.approx(g, abs=1e-9)
        assert (k1 + k2) / 2 == pytest.approx(h, abs=1e-12)
        assert norm(d1) == pytest.approx(1.0, abs=1e-9)
        assert sum(a * b for a, b in zip(d1, d2)) == pytest.approx(0.0, abs=1e-9)
        rho = norm(p)
        if abs(p[2]) > 0.7 * rho:
            continue  # near the poles the triangle fans make the limit less round
        # A Catmull-Clark sphere only approximates a sphere: within 2% of -1/rho (outward
        # normals give H = -1/R), rho being the point's distance to the centre.
        assert k1 * rho == pytest.approx(-1.0, abs=0.02)
        assert k2 * rho == pytest.approx(-1.0, abs=0.02)
        # rho itself is close to the control radius 2.
        assert rho == pytest.approx(2.0, rel=0.02)
        checked += 1
    assert checked > 1000


def test_isophotes_of_a_sphere_are_circles_at_their_polar_angle(sphere):
    for degrees in (40.0, 70.0, 90.0, 120.0):
        theta = math.radians(degrees)
        lines = sphere.light_lines(linea.Field.ISOPHOTE, math.cos(theta), level=2)
        assert len(lines) == 1, degrees
        line = lines[0]
        assert isinstance(line, linea.LightLine) and line.closed is True
        points = plain(line.points)
        assert len(points) > 64 and all(len(p) == 3 for p in points)
        # The Catmull-Clark sphere's normals deviate from radial by < 0.01 rad.
        for p in points:
            assert polar_angle(p) == pytest.approx(theta, abs=0.01), degrees


def test_isophote_values_and_statistics_of_a_sphere(sphere):
    points, normals = sphere.limit_points(2)
    values = sphere.field_values(linea.Field.ISOPHOTE, level=2, light_direction=(0, 0, 1))
    # <N, B> with B = z is the z component of the limit normal.
    assert plain(values) == pytest.approx([n[2] for n in plain(normals)], abs=1e-12)
    stats = sphere.field_statistics(linea.Field.ISOPHOTE, level=2)
    assert isinstance(stats, linea.FieldStatistics)
    assert stats.count == len(values)
    assert stats.min == pytest.approx(-1.0, abs=1e-9) and stats.max == pytest.approx(1.0, abs=1e-9)
    assert stats.min == min(plain(values)) and stats.max == max(plain(values))
    # A region: the vertex whose normal is closest to B, given three times (repeats count).
    top = max(range(len(values)), key=lambda i: plain(values)[i])
    region = sphere.field_statistics(linea.Field.ISOPHOTE, level=2, vertices=[top, top, top])
    assert region.count == 3
    assert region.mean == pytest.approx(plain(values)[top], abs=1e-12)
    assert region.rms == pytest.approx(abs(plain(values)[top]), abs=1e-12)


def test_deviation_to_itself_is_zero_and_to_a_translated_grid_is_the_offset():
    positions, faces = grid(5, 4)
    raised = [[x, y, z + 0.25] for x, y, z in positions]
    with linea.Surface.from_arrays(positions, faces) as plane, \
            linea.Surface.from_arrays(raised, faces) as lifted:
        n = plane.level_counts(0).vertex_count
        assert plain(plane.deviation(plane)) == [0.0] * n
        to_lifted = plain(plane.deviation(lifted))
        assert len(to_lifted) == n
        assert to_lifted == pytest.approx([0.25] * n, abs=1e-12)
        # The same numbers as the DEVIATION field, with the reference as a field option.
        field = plain(plane.field_values(linea.Field.DEVIATION, reference=lifted,
                                         reference_level=0))
        assert field == pytest.approx(to_lifted, abs=1e-15)
        with pytest.raises(linea.InvalidArgumentError, match="reference: must be a Surface"):
            plane.deviation(positions)


def test_highlight_line_of_a_plane_is_its_trace():
    # Highlight with B = x through A = (0, 1.5, 0): zero where Q.y = 1.5.
    positions, faces = grid(4, 3)
    with linea.Surface.from_arrays(positions, faces) as plane:
        lines = plane.light_lines(linea.Field.HIGHLIGHT, 0.0, light_direction=(1, 0, 0),
                                  light_point=(0, 1.5, 0))
        assert len(lines) == 1 and lines[0].closed is False
        points = plain(lines[0].points)
        assert len(points) >= 2
        for p in points:
            assert p[1] == pytest.approx(1.5, abs=1e-12)
        # No level set at a value the field never takes: no lines, not an error.
        assert plane.light_lines(linea.Field.ISOPHOTE, 0.5) == []


def test_bspline_curvature_of_a_flat_patch_is_zero_and_of_a_sphere_one_over_r():
    with flat_patch() as patch:
        c = patch.curvature(0.3, 0.6)
        assert isinstance(c, linea.Principal)
        assert c.k1 == pytest.approx(0.0, abs=1e-12) and c.k2 == pytest.approx(0.0, abs=1e-12)
        assert plain(c.direction1)[2] == pytest.approx(0.0, abs=1e-12)
        assert norm(plain(c.direction1)) == pytest.approx(1.0, abs=1e-12)
    r = 2.5
    with sphere_octant(r) as octant:
        for u, v in ((0.2, 0.3), (0.5, 0.7)):
            c = octant.curvature(u, v)
            # Inward normals: +1/r; k = H +- sqrt(H^2 - K) turns 1e-16 round-off into 1e-8.
            assert c.k1 == pytest.approx(1 / r, abs=1e-7)
            assert c.k2 == pytest.approx(1 / r, abs=1e-7)
            d1, d2 = plain(c.direction1), plain(c.direction2)
            assert sum(a * b for a, b in zip(d1, d2)) == pytest.approx(0.0, abs=1e-9)


def test_bspline_field_values_are_a_grid():
    r = 3.0
    with sphere_octant(r) as octant:
        values = octant.field_values(linea.Field.GAUSSIAN, 5, 4)
        rows = plain(values)
        assert len(rows) == 5 and all(len(row) == 4 for row in rows)
        # K = 1/r^2 everywhere but at the pole (u = 1, the last row), where it is 0.
        for row in rows[:-1]:
            assert row == pytest.approx([1 / r ** 2] * 4, abs=1e-9)
        assert rows[-1] == [0.0] * 4
        mean = octant.field_statistics(linea.Field.MEAN, (0.1, 0.9), (0.0, 1.0), samples=8)
        assert mean.count == 64
        assert mean.min == pytest.approx(1 / r, abs=1e-9)
        assert mean.max == pytest.approx(1 / r, abs=1e-9)
        assert mean.rms == pytest.approx(1 / r, abs=1e-9)
    with flat_patch() as patch:
        iso = plain(patch.field_values(linea.Field.ISOPHOTE, 3, 3, light_direction=(0, 0, 2)))
        assert iso == [[pytest.approx(1.0, abs=1e-12)] * 3] * 3


def test_bspline_isophotes_of_a_sphere_octant_are_arcs_at_their_angle():
    r = 3.0
    with sphere_octant(r) as octant:
        for degrees in (20.0, 45.0, 80.0):
            theta = math.radians(degrees)
            # The octant's normals point inwards: light from -z.
            lines = octant.light_lines(linea.Field.ISOPHOTE, math.cos(theta), samples=64,
                                       light_direction=(0, 0, -1))
            assert len(lines) == 1 and lines[0].closed is False
            points = plain(lines[0].points)
            assert len(points) > 10
            # Chords between exact samples 1/64 of a quarter circle apart.
            for p in points:
                assert polar_angle(p) == pytest.approx(theta, abs=2e-3)
                assert norm(p) == pytest.approx(r, abs=2e-3 * r)


def test_bspline_render_png(tmp_path):
    path = tmp_path / "octant.png"
    with sphere_octant(2.0) as octant:
        octant.render_png(path, samples=24, width=80, height=60, field=linea.Field.ISOPHOTE,
                          stripes=True, lines=3, wireframe=True)
        data = path.read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n"
        assert int.from_bytes(data[16:20], "big") == 80
        assert int.from_bytes(data[20:24], "big") == 60
        # The same surface and options give the same bytes.
        octant.render_png(tmp_path / "again.png", samples=24, width=80, height=60,
                          field=linea.Field.ISOPHOTE, stripes=True, lines=3, wireframe=True)
        assert (tmp_path / "again.png").read_bytes() == data
        with pytest.raises(linea.InvalidArgumentError, match="samples: 1 is not in 2..4096"):
            octant.render_png(tmp_path / "no.png", samples=1)
        with pytest.raises(linea.InvalidArgumentError, match="options.field: DEVIATION"):
            octant.render_png(tmp_path / "no.png", field=linea.Field.DEVIATION)
        assert not (tmp_path / "no.png").exists()


def test_surface_render_png_with_deviation_and_lines(tmp_path):
    positions, faces = grid(4, 4)
    bumped = [[x, y, 0.3 if (x, y) == (2.0, 2.0) else z] for x, y, z in positions]
    with linea.Surface.from_arrays(positions, faces) as plane, \
            linea.Surface.from_arrays(bumped, faces) as bump:
        bump.refine(2)
        bump.render_png(tmp_path / "deviation.png", width=64, height=48,
                        field=linea.Field.DEVIATION, reference=plane, reference_level=0, lines=4)
        assert (tmp_path / "deviation.png").read_bytes()[:4] == b"\x89PNG"
        # The deviation field needs its reference.
        with pytest.raises(linea.InvalidArgumentError,
                           match="options.reference: must not be NULL"):
            bump.render_png(tmp_path / "no.png", field=linea.Field.DEVIATION)
        with pytest.raises(linea.InvalidArgumentError, match="reference: must be a Surface"):
            bump.render_png(tmp_path / "no.png", field=linea.Field.DEVIATION, reference="plane")
        assert not (tmp_path / "no.png").exists()


def test_bad_arguments_raise_naming_the_parameter(sphere):
    with pytest.raises(linea.OutOfRangeError, match="level: 7 is not held"):
        sphere.principal_curvatures(7)
    with pytest.raises(linea.InvalidArgumentError, match="vertex_count: is 0"):
        sphere.field_statistics(linea.Field.MEAN, level=2, vertices=[])
    with pytest.raises(linea.InvalidArgumentError,
                       match="options.light_direction: must not be zero"):
        sphere.field_values(linea.Field.ISOPHOTE, level=2, light_direction=(0, 0, 0))
    with pytest.raises(linea.InvalidArgumentError, match="options.field: NONE"):
        sphere.field_values(linea.Field.NONE, level=2)
    with pytest.raises(linea.InvalidArgumentError, match="field: 42 is not a Field"):
        sphere.field_values(42, level=2)
    with pytest.raises(linea.InvalidArgumentError, match="colour"):
        sphere.field_values(linea.Field.ISOPHOTE, colour=1)
    with pytest.raises(linea.InvalidArgumentError, match="value: must be a finite number"):
        sphere.light_lines(linea.Field.ISOPHOTE, float("nan"), level=2)
    with pytest.raises(linea.OutOfRangeError, match=r"vertices\[0\]: 10000000 is not a vertex"):
        sphere.field_statistics(linea.Field.MEAN, level=2, vertices=[10 ** 7])
    with flat_patch() as patch:
        with pytest.raises(linea.InvalidArgumentError, match="samples_u"):
            patch.field_values(linea.Field.MEAN, 1, 4)
        with pytest.raises(linea.OutOfRangeError, match="u: 1.5 is outside the parameter range"):
            patch.curvature(1.5, 0.5)
        with linea.Surface.from_arrays(*grid(2, 2)) as plane:
            with pytest.raises(linea.InvalidArgumentError,
                               match="options.field: DEVIATION is measured on subdivision"):
                patch.field_values(linea.Field.DEVIATION, 3, 3, reference=plane)
        with pytest.raises(linea.InvalidArgumentError, match="u_range"):
            patch.field_statistics(linea.Field.MEAN, 0.5, (0, 1))
        with pytest.raises(linea.InvalidArgumentError, match="u1: is smaller than u0"):
            patch.field_statistics(linea.Field.MEAN, (0.8, 0.2), (0, 1))
