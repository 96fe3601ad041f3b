"""Surface: arrays and files, info, creases, refinement, limit evaluation, curvature, PNG."""
import math
import os

import pytest

import linea

from conftest import cube, grid, plain


def test_from_arrays_info_and_levels():
    positions, faces = cube()
    with linea.Surface.from_arrays(positions, faces) as surface:
        info = surface.info()
        assert (info.vertex_count, info.face_count, info.edge_count) == (8, 6, 12)
        assert info.euler_characteristic == 2 and info.genus == 0
        assert info.boundary_edge_count == 0 and info.refined_level == 0
        assert surface.scheme == linea.Scheme.CATMULL_CLARK
        assert surface.boundary == linea.Boundary.EDGE_AND_CORNER
        assert plain(surface.positions()) == positions
        assert surface.faces() == faces
        surface.refine(2)
        # Each Catmull-Clark step makes every quad four: 6 * 16 faces, V - E + F = 2.
        assert surface.level_counts(2) == linea.LevelCounts(98, 96, 384)
        assert surface.info().refined_level == 2
        sizes, vertices = surface.face_arrays(2)
        assert plain(sizes) == [4] * 96 and len(vertices) == 384
        # The limit of a cube lies strictly inside it, symmetric about the origin.
        points, normals = surface.limit_points(2)
        for p, n in zip(plain(points), plain(normals)):
            assert max(abs(c) for c in p) < 1.0
            assert math.isclose(sum(c * c for c in n), 1.0, rel_tol=1e-12)
            assert sum(a * b for a, b in zip(p, n)) > 0  # normals point outwards


def test_scheme_and_boundary_options():
    positions, faces = grid(2, 2)
    with linea.Surface.from_arrays(positions, faces, scheme=linea.Scheme.BILINEAR,
                                   boundary=linea.Boundary.EDGE_ONLY) as surface:
        assert surface.scheme == linea.Scheme.BILINEAR
        assert surface.boundary == linea.Boundary.EDGE_ONLY
        surface.refine(1)
        # Bilinear splitting keeps the corner vertices where they are.
        assert plain(surface.positions(1))[:9] == positions


def test_files_round_trip(tmp_path):
    positions, faces = cube()
    path = tmp_path / "cube.obj"
    with linea.Surface.from_arrays(positions, faces) as surface:
        surface.set_edge_sharpness(4, 5, 10.0)
        surface.write(path)
        surface.refine(1)
        surface.write(str(tmp_path / "cube1.ply"), level=1)
    assert "t crease" in path.read_text()
    with linea.Surface.from_file(path) as again:
        assert plain(again.positions()) == positions
        assert again.edge_sharpness(4, 5) == 10.0
    with linea.Surface.from_file(tmp_path / "cube1.ply") as level1:
        assert level1.info().face_count == 24


def test_level_path_follows_the_row_at_level_one():
    positions, faces = grid(4, 2)
    with linea.Surface.from_arrays(positions, faces) as surface:
        surface.refine(1)
        path = [int(v) for v in surface.level_path(1, [6, 7, 8])]
        assert len(path) == 5
        points = plain(surface.positions(1))
        # On a flat unit grid the row y = 1 is sampled every half at level 1.
        assert [points[v][0] for v in path] == pytest.approx([1.0, 1.5, 2.0, 2.5, 3.0])
        assert all(points[v][1] == pytest.approx(1.0) for v in path)
        with pytest.raises(linea.LineaError, match=r"path\[2\]"):
            surface.level_path(1, [6, 7, 9])


def test_creases_are_kept_through_refinement():
    positions, faces = cube()
    with linea.Surface.from_arrays(positions, faces) as surface:
        surface.set_edge_sharpness(4, 5, 2.5)
        surface.set_vertex_sharpness(6, 3.0)
        assert surface.edge_sharpness(5, 4) == 2.5
        assert surface.vertex_sharpness(6) == 3.0
        assert surface.info().crease_edge_count == 1
        edges, sharpness = surface.creases(0)
        assert [sorted(e) for e in plain(edges)] == [[4, 5]] and plain(sharpness) == [2.5]
        surface.refine(1)
        edges1, sharpness1 = surface.creases(1)
        # The edge splits in two; semi-sharp creases lose one per level.
        assert len(plain(edges1)) == 2 and plain(sharpness1) == [1.5, 1.5]
        surface.set_edge_sharpness(4, 5, 0.0)
        assert surface.info().crease_edge_count == 0


def test_limit_evaluate_on_a_flat_grid():
    positions, faces = grid(4, 4)
    with linea.Surface.from_arrays(positions, faces) as surface:
        point = surface.limit_evaluate(5, 0.5, 0.5)  # the face (1..2) x (1..2)
        assert plain(point.position) == pytest.approx([1.5, 1.5, 0.0], abs=1e-12)
        assert plain(point.normal) == pytest.approx([0, 0, 1], abs=1e-12)
        assert plain(point.du) == pytest.approx([1, 0, 0], abs=1e-12)
        assert plain(point.dv) == pytest.approx([0, 1, 0], abs=1e-12)


def test_curvature_of_a_sphere_like_cube():
    positions, faces = cube()
    with linea.Surface.from_arrays(positions, faces) as surface:
        surface.refine(3)
        gaussian, mean = surface.curvature(3)
        assert len(gaussian) == surface.level_counts(3).vertex_count
        # A convex closed surface with outward normals: K > 0, H < 0 (the header's convention).
        assert min(plain(gaussian)) > 0 and max(plain(mean)) < 0


def test_render_png(tmp_path):
    positions, faces = cube()
    path = tmp_path / "cube.png"
    with linea.Surface.from_arrays(positions, faces) as surface:
        surface.refine(2)
        surface.render_png(path, width=64, height=48, field=linea.Field.GAUSSIAN, wireframe=True,
                           camera_position=(3, -4, 2.5))
        data = path.read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n"
        assert int.from_bytes(data[16:20], "big") == 64 and int.from_bytes(data[20:24], "big") == 48
        with pytest.raises(linea.InvalidArgumentError, match="width"):
            surface.render_png(tmp_path / "no.png", width=0)
        with pytest.raises(linea.InvalidArgumentError, match="colour"):
            surface.render_png(tmp_path / "no.png", colour=1)
        assert not (tmp_path / "no.png").exists()


def test_bad_meshes_raise_with_the_parameter_named():
    # Three triangles on the edge (0, 1): not manifold.
    positions = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1]]
    with pytest.raises(linea.InvalidMeshError) as error:
        linea.Surface.from_arrays(positions, [[0, 1, 2], [1, 0, 3], [0, 1, 4]])
    assert error.value.status == linea.Status.ERROR_INVALID_MESH
    assert "face_vertices" in error.value.message
    with pytest.raises(linea.InvalidArgumentError, match="face_vertices"):
        linea.Surface.from_arrays(positions, [[0, 1, 7]])
    with pytest.raises(linea.InvalidArgumentError, match="positions"):
        linea.Surface.from_arrays([0, 0, 0, 1], [[0, 1, 2]])
    with pytest.raises(linea.InvalidArgumentError, match="positions"):
        linea.Surface.from_arrays([[0, 0, float("nan")], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]])
    with pytest.raises(linea.LineaError):
        linea.Surface.from_arrays(None, [[0, 1, 2]])


def test_bad_calls_leave_the_surface_unchanged(tmp_path):
    positions, faces = cube()
    with linea.Surface.from_arrays(positions, faces) as surface:
        surface.refine(1)
        before = (surface.info(), plain(surface.positions(1)))
        with pytest.raises(linea.OutOfRangeError) as error:
            surface.positions(5)
        assert "level" in error.value.message
        with pytest.raises(linea.LineaError, match="level"):
            surface.refine(11)
        with pytest.raises(linea.LineaError, match="sharpness"):
            surface.set_edge_sharpness(4, 5, -1.0)
        with pytest.raises(linea.LineaError):
            surface.set_edge_sharpness(0, 7, 1.0)  # not an edge
        with pytest.raises(linea.UnsupportedError):
            surface.write(tmp_path / "cube.xyz")
        assert (surface.info(), plain(surface.positions(1))) == before


def test_file_errors():
    with pytest.raises(linea.FileError) as error:
        linea.Surface.from_file("/nonexistent/mesh.obj")
    assert "/nonexistent/mesh.obj" in str(error.value)


def test_parse_errors_give_the_line(tmp_path):
    path = tmp_path / "bad.obj"
    path.write_text("v 0 0 0\nv 1 0\n")
    with pytest.raises(linea.ParseError, match="bad.obj:2"):
        linea.Surface.from_file(path)


def test_a_closed_surface_answers_invalid_handle():
    positions, faces = cube()
    surface = linea.Surface.from_arrays(positions, faces)
    clone = surface.clone()
    surface.close()
    assert surface.closed
    with pytest.raises(linea.InvalidHandleError, match="surface"):
        surface.info()
    assert clone.info().vertex_count == 8  # the clone is independent
    with clone:
        pass
    assert clone.closed


def test_version():
    assert linea.version().count(".") == 2
    assert linea.version_number() // 10000 == 0
    assert os.path.exists(linea.library_path)
