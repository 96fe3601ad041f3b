"""The B-spline feature model from Python: character lines in the history, editing, undo/redo,
model files."""
import math

import pytest

import linea

from conftest import plain

NET = 10


def plate():
    """A flat cubic plate over [0, 1]^2, its control points at the Greville abscissae."""
    knots = [min(1.0, max(0.0, (k - 3) / (NET - 3))) for k in range(NET + 4)]
    greville = [(knots[i + 1] + knots[i + 2] + knots[i + 3]) / 3 for i in range(NET)]
    points = [[x, y, 0.0] for x in greville for y in greville]
    return linea.BSpline.create(3, 3, NET, NET, points)


def circle(cx, cy, radius, n=16):
    return [[cx + radius * math.cos(2 * math.pi * (k % n) / n),
             cy + radius * math.sin(2 * math.pi * (k % n) / n), 0.0] for k in range(n + 1)]


def ridge(lift, cx=0.5, cy=0.5):
    return linea.CharacterLine([[cx - 0.1, cy, lift], [cx + 0.1, cy, lift]], circle(cx, cy, 0.3),
                               target_points=4, limiting_points=12, adaptive_epsilon=0.0,
                               knots_auto=False)


def net(surface):
    return plain(surface.control_points())


def test_a_character_line_is_recorded_with_its_parameters():
    with plate() as surface:
        assert len(surface.history) == 0
        surface.apply_character_line(ridge(0.05))
        surface.move_control_point(1, 8, [0.1, 0.9, 0.2])
        history = surface.history
        assert len(history) == 2
        first, move = list(history)
        assert (first.id, first.kind, first.state) == (1, linea.HistoryKind.CHARACTER_LINE,
                                                       linea.EntryState.ACTIVE)
        assert move.kind == linea.HistoryKind.VERTEX_MOVE and move.position == (0.1, 0.9, 0.2)
        assert history.control_point(1) == (1, 8)
        line = history.params(0)
        assert plain(line.target) == [[0.4, 0.5, 0.05], [0.6, 0.5, 0.05]]
        assert plain(line.limiting) == circle(0.5, 0.5, 0.3)
        assert line.fields["target_points"] == 4 and line.fields["knots_auto"] is False
        assert len(history.diagnostics(0)) == 0
        assert surface.undo_count == linea.UndoCounts(2, 0)


def test_editing_equals_a_fresh_build_and_undo_restores_bit_for_bit():
    with plate() as surface, plate() as fresh:
        start = net(surface)
        surface.apply_character_line(ridge(0.05))
        surface.move_control_point(1, 8, [0.1, 0.9, 0.2])
        before = net(surface)
        report = surface.history.edit(0, ridge(0.08))
        assert report.target_constraints > 0
        fresh.apply_character_line(ridge(0.08))
        fresh.move_control_point(1, 8, [0.1, 0.9, 0.2])
        for a, b in zip(net(surface), net(fresh)):
            assert a == pytest.approx(b, abs=1e-12)
        surface.undo()
        assert net(surface) == before
        surface.redo()
        assert net(surface) == net(fresh)
        surface.history.suppress(0)
        assert surface.history[0].state == linea.EntryState.SUPPRESSED
        surface.history.restore(0)
        surface.history.move(1, 0)
        assert surface.history[0].id == 2
        surface.history.delete(1)
        while surface.undo_count.undo:
            surface.undo()
        assert net(surface) == start
        with pytest.raises(linea.OutOfRangeError):
            surface.undo()


def test_a_refused_edit_raises_with_diagnostics_and_changes_nothing():
    with plate() as surface:
        surface.apply_character_line(ridge(0.05))
        before = net(surface)
        outside = linea.CharacterLine([[0.02, 0.02, 0.05], [0.05, 0.02, 0.05]],
                                      circle(0.5, 0.5, 0.3), target_points=4, limiting_points=12,
                                      adaptive_epsilon=0.0, knots_auto=False)
        with pytest.raises(linea.InvalidArgumentError) as error:
            surface.history.edit(0, outside)
        assert "params.target" in str(error.value)
        assert len(error.value.diagnostics) == 1
        assert net(surface) == before
        with pytest.raises(linea.InvalidArgumentError):
            surface.history.edit(0, "line")


def test_save_load_save_is_byte_identical(tmp_path):
    with plate() as surface:
        surface.apply_character_line(ridge(0.05))
        surface.move_control_point(2, 7, [0.25, 0.7, 0.125])
        a, b = tmp_path / "a.json", tmp_path / "b.json"
        surface.save_model(a)
        with linea.BSpline.from_model(a) as loaded:
            loaded.save_model(b)
            assert a.read_bytes() == b.read_bytes()
            assert net(loaded) == net(surface)
            assert len(loaded.history) == 2
        bad = tmp_path / "bad.json"
        bad.write_text(a.read_text().replace('"version": 1', '"version": 2'))
        with pytest.raises(linea.UnsupportedError):
            linea.BSpline.from_model(bad)
        bad.write_text(a.read_text().replace('"relaxation":0.0', '"relaxation":"x"'))
        with pytest.raises(linea.ParseError) as error:
            linea.BSpline.from_model(bad)
        assert "features[0].relaxation" in str(error.value)
