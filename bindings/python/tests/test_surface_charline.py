"""Character lines on a subdivision surface from Python: applying one, its history entry,
reading and editing its parameters, undo/redo."""
import math

import pytest

import linea

from conftest import grid, plain

N = 12  # a flat 12 x 12 grid of unit squares


def circle(cx, cy, radius, n=36):
    return [[cx + radius * math.cos(2 * math.pi * (k % n) / n),
             cy + radius * math.sin(2 * math.pi * (k % n) / n), 0.0] for k in range(n + 1)]


def ridge(lift):
    """A slanted line lifted over the middle of the grid, inside a circle of radius 3.5."""
    return linea.CharacterLine([[4.5, 5.5, lift], [7.5, 6.5, 1.5 * lift]], circle(6, 6, 3.5),
                               target_points=6, limiting_points=20, max_steps=0)


def flat():
    positions, faces = grid(N, N)
    return linea.Surface.from_arrays(positions, faces)


def test_a_character_line_deforms_the_surface_and_is_one_history_entry():
    with flat() as surface:
        before = plain(surface.positions())
        report = surface.apply_character_line(ridge(0.3))
        assert report.target_constraints == 6 and report.free_nodes > 10
        after = plain(surface.positions())
        moved = [v for v in range(len(before)) if before[v] != after[v]]
        assert moved and all(after[v][2] != 0.0 for v in moved)
        assert len(surface.history) == 1
        entry = surface.history[0]
        assert (entry.kind, entry.state) == (linea.HistoryKind.CHARACTER_LINE, linea.EntryState.ACTIVE)
        assert entry.added_vertex_count == len(moved) and entry.vertex_count == 0
        assert surface.undo_count == linea.UndoCounts(1, 0)
        surface.undo()
        assert plain(surface.positions()) == before
        surface.redo()
        assert plain(surface.positions()) == after


def test_the_parameters_read_back_and_an_edit_equals_a_fresh_build():
    with flat() as surface, flat() as fresh:
        surface.apply_character_line(ridge(0.3))
        before = plain(surface.positions())
        line = surface.history.params(0)
        assert isinstance(line, linea.CharacterLine)
        assert plain(line.target) == plain(ridge(0.3).target) == [[4.5, 5.5, 0.3], [7.5, 6.5, 1.5 * 0.3]]
        assert plain(line.limiting) == circle(6, 6, 3.5)
        assert line.fields["target_points"] == 6 and line.fields["max_steps"] == 0

        report = surface.history.edit(0, ridge(0.4))
        assert report.target_constraints == 6
        assert plain(surface.history.params(0).target) == [[4.5, 5.5, 0.4], [7.5, 6.5, 1.5 * 0.4]]
        fresh.apply_character_line(ridge(0.4))
        assert plain(surface.positions()) == plain(fresh.positions())
        surface.undo()
        assert plain(surface.positions()) == before
        surface.redo()
        assert plain(surface.positions()) == plain(fresh.positions())


def test_a_line_that_does_not_fit_raises_and_changes_nothing():
    with flat() as surface:
        surface.apply_character_line(ridge(0.3))
        before = plain(surface.positions())
        far = linea.CharacterLine([[4.5, 5.5, 0.3], [7.5, 6.5, 0.45]], circle(6, 6, 3.5, 36),
                                  target_points=6, limiting_points=20, max_steps=0)
        far.limiting = [[x, y, 5.0] for x, y, _ in far.limiting]  # far above the surface
        with pytest.raises(linea.InvalidArgumentError) as refused:
            surface.history.edit(0, far)
        assert "limiting" in str(refused.value)
        assert refused.value.diagnostics and refused.value.diagnostics[0].parameter == "params.limiting"
        assert plain(surface.positions()) == before
        assert plain(surface.history.params(0).limiting) == circle(6, 6, 3.5)
        with pytest.raises(linea.InvalidArgumentError, match="line"):
            surface.apply_character_line("not a line")
        with pytest.raises(linea.InvalidArgumentError, match="feature"):
            surface.history.edit(0, "not a line")
        assert surface.undo_count == linea.UndoCounts(1, 0)
