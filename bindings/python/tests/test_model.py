"""The feature model from Python: the history, editing entries, undo/redo, model files."""
import pytest

import linea

from conftest import grid, plain

NX, NY = 12, 10
SECTION = [[-0.2, 0, 0], [-0.1, 0, 0.3], [0.1, 0, 0.3], [0.2, 0, 0]]


def vertex(i, j):
    return j * (NX + 1) + i


def rib(row, k=1.0):
    return linea.Sweep(linea.FeatureClass.RIB, section=SECTION,
                       directrix=[vertex(i, row) for i in range(2, 9)], k=k)


def modelled(ks=(1.0, 1.0, 1.0)):
    """A flat grid with ribs along rows 2, 5 and 8, inserted one after the other."""
    positions, faces = grid(NX, NY)
    surface = linea.Surface.from_arrays(positions, faces)
    for row, k in zip((2, 5, 8), ks):
        surface.insert_sweep(rib(row, k)).close()
    return surface


def flat(points):
    return [c for p in plain(points) for c in p]


def state(surface):
    """The control mesh and the history's sizes, exactly."""
    return (plain(surface.positions()), surface.faces(), len(surface.history),
            surface.undo_count.undo)


def test_insertions_are_recorded_in_the_history():
    with modelled() as surface:
        history = surface.history
        assert len(history) == 3
        entries = list(history)
        assert [e.id for e in entries] == [1, 2, 3]
        for entry in entries:
            assert entry.kind == linea.HistoryKind.SWEEP
            assert entry.feature_class == linea.FeatureClass.RIB
            assert entry.state == linea.EntryState.ACTIVE
            assert (entry.vertex_count, entry.removed_vertex_count) == (7, 7)
        assert plain(history.vertices(1)) == [vertex(i, 5) for i in range(2, 9)]
        params = history.params(-1)
        assert params.feature_class == linea.FeatureClass.RIB
        assert params.section == SECTION and params.k == 1.0
        assert params.directrix == [vertex(i, 8) for i in range(2, 9)]
        assert len(history.diagnostics(0)) == 0
        assert surface.undo_count == linea.UndoCounts(3, 0)


def test_editing_a_scale_equals_building_the_edited_history_from_scratch():
    with modelled() as surface, modelled(ks=(1.6, 1.0, 1.0)) as scratch:
        edited = surface.history.params(0)
        edited.k = 1.6
        surface.history.edit(0, edited)
        assert surface.faces() == scratch.faces()
        assert flat(surface.positions()) == pytest.approx(flat(scratch.positions()), abs=1e-12)
        assert max(p[2] for p in plain(surface.positions())) == pytest.approx(0.3 * 1.6)


def test_a_refused_edit_raises_its_diagnostics_and_changes_nothing():
    with modelled() as surface:
        before = state(surface)
        with pytest.raises(linea.InvalidArgumentError) as error:
            surface.history.edit(0, rib(2, k=-2.0))
        assert "negative_scale" in {d.code_name for d in error.value.diagnostics}
        assert error.value.function == "linea_surface_feature_set_params"
        with pytest.raises(linea.OutOfRangeError):
            surface.history.delete(7)
        with pytest.raises(linea.InvalidArgumentError, match="feature"):
            surface.history.edit(0, "k = 2")
        assert state(surface) == before


def test_suppress_move_delete_and_vertex_moves_undo_and_redo_exactly():
    with modelled() as surface:
        history = surface.history
        states = [state(surface)]
        history.suppress(1)
        assert history[1].state == linea.EntryState.SUPPRESSED
        assert max(p[2] for p in plain(surface.positions())) == pytest.approx(0.3)
        states.append(state(surface))
        surface.move_vertex(vertex(11, 1), (11.0, 1.0, 0.9))
        assert history[3].kind == linea.HistoryKind.VERTEX_MOVE
        assert history[3].position == (11.0, 1.0, 0.9)
        assert plain(surface.positions())[vertex(11, 1)] == [11.0, 1.0, 0.9]
        states.append(state(surface))
        history.move(3, 0)
        assert history[0].kind == linea.HistoryKind.VERTEX_MOVE
        states.append(state(surface))
        history.delete(2)
        assert len(history) == 3
        states.append(state(surface))
        for expected in reversed(states[:-1]):
            surface.undo()
            now = state(surface)
            assert now == expected
        assert surface.undo_count.redo == len(states) - 1
        for expected in states[1:]:
            surface.redo()
            assert state(surface) == expected
        with pytest.raises(linea.OutOfRangeError):
            surface.redo()


def test_undo_with_nothing_to_undo_is_out_of_range():
    positions, faces = grid(3, 3)
    with linea.Surface.from_arrays(positions, faces) as surface:
        assert len(surface.history) == 0
        with pytest.raises(linea.OutOfRangeError) as error:
            surface.undo()
        assert error.value.message
        with pytest.raises(linea.InvalidArgumentError, match="position"):
            surface.move_vertex(5, (1.0, float("nan"), 0.0))
        with pytest.raises(linea.InvalidArgumentError, match="position"):
            surface.move_vertex(5, (1.0, 2.0))
        assert len(surface.history) == 0


def test_a_model_file_round_trips_the_history(tmp_path):
    path = tmp_path / "model.json"
    with modelled() as surface:
        surface.history.suppress(2)
        surface.save_model(path)
        with linea.Surface.from_model(path) as again:
            assert [(e.id, e.kind, e.state) for e in again.history] == \
                [(e.id, e.kind, e.state) for e in surface.history]
            assert again.faces() == surface.faces()
            assert flat(again.positions()) == pytest.approx(flat(surface.positions()), abs=1e-12)
            again.history.restore(2)
            assert again.history[2].state == linea.EntryState.ACTIVE


def test_bad_model_files():
    with pytest.raises(linea.FileError):
        linea.Surface.from_model("/nonexistent/model.json")


def test_bad_model_file_contents(tmp_path):
    path = tmp_path / "broken.json"
    path.write_text('{"format": "linea-model", "version": 1, "base": 3}')
    with pytest.raises(linea.LineaError) as error:
        linea.Surface.from_model(path)
    assert error.value.status in (linea.Status.ERROR_PARSE, linea.Status.ERROR_UNSUPPORTED)
    assert error.value.message
