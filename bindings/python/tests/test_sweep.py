"""Sweep-like features from Python: rib, mixed groove, patterns, diagnostics, the Edit."""
import pytest

import linea

from conftest import GRID_NX, GRID_NY, ROW3, TENT, grid, plain

ROW_WIDTH = GRID_NX + 1


def max_height(surface):
    return max(p[2] for p in plain(surface.positions()))


def min_height(surface):
    return min(p[2] for p in plain(surface.positions()))


def test_rib_insertion_changes_only_the_ring(flat_grid):
    surface, positions, faces = flat_grid
    before = surface.info()
    with surface.insert_sweep(linea.Sweep(linea.FeatureClass.RIB, section=TENT,
                                          directrix=ROW3)) as edit:
        s = edit.summary
        assert (s.vertices_before, s.faces_before) == (77, 60)
        assert s.vertices_after == s.vertices_before - s.removed_vertex_count + \
            s.added_vertex_count
        assert s.faces_after == s.faces_before - s.removed_face_count + s.added_face_count
        removed_vertices, removed_faces = edit.removed()
        assert plain(removed_vertices) == ROW3  # the directrix is replaced
        assert s.removed_face_count == s.influence_face_count == 16  # its 1-ring: 2 x 8 faces
        added_indices, added_positions = edit.added_vertices()
        assert len(added_indices) == s.added_vertex_count
        # Every vertex that was not removed keeps its index and its position.
        after = plain(surface.positions())
        assert len(after) == s.vertices_after
        kept = [i for i in range(77) if i not in ROW3]
        vertex_from, vertex_to, _, _ = edit.moved()
        moved = dict(zip(plain(vertex_from), plain(vertex_to)))
        for i in kept:
            assert after[moved.get(i, i)] == positions[i]
        # The tent is 0.4 high (k = 1, alpha = 1); the grid is at z = 0.
        assert max_height(surface) == pytest.approx(0.4, abs=1e-9)
        assert min_height(surface) == 0.0
        assert max(p[2] for p in plain(added_positions)) == pytest.approx(0.4, abs=1e-9)
    info = surface.info()
    # A rib on a disc keeps it a disc: Euler characteristic 1, one boundary loop.
    assert info.euler_characteristic == before.euler_characteristic == 1
    assert info.boundary_loop_count == 1 and info.component_count == 1
    assert info.vertex_count == s.vertices_after and info.face_count == s.faces_after


def test_the_edit_applied_to_our_own_arrays_gives_the_surface(flat_grid):
    surface, positions, faces = flat_grid
    with surface.insert_sweep(linea.Sweep(linea.FeatureClass.RIB, section=TENT,
                                          directrix=ROW3, crease_sharpness=2.0)) as edit:
        new_positions, new_faces = edit.apply(positions, faces)
        with pytest.raises(linea.InvalidArgumentError, match="positions"):
            edit.apply(positions[:-1], faces)
    assert new_positions == plain(surface.positions())
    assert new_faces == surface.faces()
    assert surface.info().crease_edge_count > 0


def test_mixed_groove_with_portions_is_deepest_in_the_middle(flat_grid):
    surface, _, _ = flat_grid
    groove = linea.Sweep(linea.FeatureClass.GROOVE, section=TENT, directrix=ROW3,
                         behaviour=linea.Behaviour.MIXED,
                         portions=[linea.Portion(0, linea.PortionLaw.MONOTONE, 0.3, 1.0),
                                   linea.Portion(3, linea.PortionLaw.MONOTONE, 1.0, 0.3)])
    assert len(surface.check_sweep(groove)) == 0
    with surface.insert_sweep(groove) as edit:
        added_indices, added = edit.added_vertices()
    # Into the surface, 0.4 deep at the middle vertex (sf = 1 there).
    assert max_height(surface) == 0.0
    assert min_height(surface) == pytest.approx(-0.4, abs=1e-9)
    # Shallower towards both ends: the deepest added point near each end is less deep.
    by_x = {}
    for p in plain(added):
        by_x.setdefault(round(p[0], 6), []).append(p[2])
    depth = {x: -min(zs) for x, zs in by_x.items()}
    assert depth[min(depth)] < depth[5.0] and depth[max(depth)] < depth[5.0]
    assert depth[min(depth)] == pytest.approx(depth[max(depth)], rel=1e-9)  # symmetric portions


def test_a_refused_feature_raises_every_diagnostic_and_changes_nothing(flat_grid):
    surface, positions, faces = flat_grid
    bad = linea.Sweep(linea.FeatureClass.RIB, section=TENT, directrix=ROW3, k=-1.0, alpha=0.0)
    found = surface.check_sweep(bad)
    assert {d.parameter for d in found} >= {"k", "alpha"}
    assert "negative_scale" in {d.code_name for d in found}
    with pytest.raises(linea.InvalidArgumentError) as error:
        surface.insert_sweep(bad)
    assert error.value.status == linea.Status.ERROR_INVALID_ARGUMENT
    assert error.value.function == "linea_surface_insert_sweep"
    assert [d.parameter for d in error.value.diagnostics] == [d.parameter for d in found]
    assert error.value.message.startswith(error.value.diagnostics[0].parameter)
    found.close()
    # Nothing changed.
    assert plain(surface.positions()) == positions and surface.faces() == faces
    # A path that is not a path of edges.
    with pytest.raises(linea.InvalidArgumentError, match=r"directrix\[1\]"):
        surface.insert_sweep(linea.Sweep(section=TENT, directrix=[35, 37, 38]))
    # Python-side checks name the parameter too.
    with pytest.raises(linea.InvalidArgumentError, match="section_points"):
        surface.insert_sweep(linea.Sweep(section=[0, 0, 0, 1], directrix=ROW3))
    with pytest.raises(linea.InvalidArgumentError, match="kk"):
        linea.Sweep(section=TENT, directrix=ROW3, kk=1)
    assert plain(surface.positions()) == positions and surface.faces() == faces


def test_a_pattern_inserts_every_member_or_none():
    positions, faces = grid(GRID_NX, GRID_NY)
    with linea.Surface.from_arrays(positions, faces) as surface:
        bump = linea.Sweep(linea.FeatureClass.BUMP, section=[[-0.3, 0, 0], [0, 0, 0.2],
                                                             [0.3, 0, 0]])
        rows = [[r * ROW_WIDTH + c for c in range(2, 9)] for r in (1, 4)]
        edits = surface.insert_pattern(bump, rows)
        assert len(edits) == 2
        for edit, row in zip(edits, rows):
            with edit:
                # A bump vanishes onto its end vertices: the inner ones are replaced.
                assert plain(edit.removed()[0]) == row[1:-1]
        assert max_height(surface) == pytest.approx(0.2, abs=1e-9)
    with linea.Surface.from_arrays(positions, faces) as surface:
        # The second member touches the boundary: both are refused, the member named.
        rows = [[2 * ROW_WIDTH + c for c in range(2, 9)], [c for c in range(2, 9)]]
        with pytest.raises(linea.InvalidArgumentError) as error:
            surface.insert_pattern(bump, rows)
        assert any(d.parameter.startswith("selections[1]") for d in error.value.diagnostics)
        assert plain(surface.positions()) == positions
        with pytest.raises(linea.InvalidArgumentError, match="closed"):
            surface.insert_pattern(bump, rows, closed=[False])


def test_a_generated_pattern_of_translated_copies():
    nx = GRID_NX
    positions, faces = grid(nx, GRID_NY)
    with linea.Surface.from_arrays(positions, faces) as surface:
        bump = linea.Sweep(linea.FeatureClass.BUMP, directrix=[ROW_WIDTH + 1, ROW_WIDTH + 2,
                                                              ROW_WIDTH + 3],
                           section=[[-0.3, 0, 0], [-0.15, 0, 0.2], [0.15, 0, 0.2], [0.3, 0, 0]])
        edits = surface.insert_generated_pattern(bump, 2, linea.Translation((5.0, 0, 0)))
        # The middle vertex of each copy, five edges apart, is replaced.
        assert [plain(e.removed()[0]) for e in edits] == [[ROW_WIDTH + 2], [ROW_WIDTH + 7]]
        for e in edits:
            e.close()
        before = plain(surface.positions())
        with pytest.raises(linea.InvalidArgumentError) as error:
            surface.insert_generated_pattern(bump, 2, linea.Translation((0.5, 0.5, 0)))
        assert error.value.diagnostics[0].parameter == "pattern.member[1]"
        with pytest.raises(linea.InvalidArgumentError, match="transform"):
            surface.insert_generated_pattern(bump, 2, (5.0, 0, 0))
        with pytest.raises(linea.InvalidArgumentError):
            surface.insert_generated_pattern(bump, 0, linea.Rotation(0.5))
        assert plain(surface.positions()) == before


def test_a_directrix_curve_is_snapped_onto_the_edges(flat_grid):
    surface, _, _ = flat_grid
    rib = linea.Sweep(linea.FeatureClass.RIB, section=TENT,
                      directrix_curve=[[2.1, 3.05, 0.1], [8, 2.95, 0.1]], snap_tolerance=0.4)
    with surface.insert_sweep(rib) as edit:
        assert plain(edit.removed()[0]) == ROW3


def test_a_closed_edit_answers_invalid_handle(flat_grid):
    surface, _, _ = flat_grid
    edit = surface.insert_sweep(linea.Sweep(section=TENT, directrix=ROW3))
    edit.close()
    with pytest.raises(linea.InvalidHandleError):
        edit.summary


def test_enum_values_out_of_range_name_the_parameter():
    with pytest.raises(linea.InvalidArgumentError, match="feature_class"):
        linea.Sweep(9, section=TENT, directrix=ROW3)
    with pytest.raises(linea.InvalidArgumentError, match=r"portions\[1\].law"):
        linea.Sweep(section=TENT, directrix=ROW3, behaviour=linea.Behaviour.MIXED,
                    portions=[(0, linea.PortionLaw.CONSTANT, 1.0), (3, 5, 1.0)]).to_c()
