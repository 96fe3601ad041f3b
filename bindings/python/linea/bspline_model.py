"""The feature model of a B-spline surface: its history of character lines and control-point
moves, edits, undo/redo and model files."""
import ctypes
from ctypes import byref, c_int32

from . import _arrays, _capi, _history, _records
from ._history import _index
from .enums import CharlineLaw, CharlineTangency
from .errors import call, invalid_argument


def _points(pointer, count):
    """count points of 3 doubles from a C array, as a list of [x, y, z]."""
    return [[pointer[3 * k + c] for c in range(3)] for k in range(count)]


def _line_from_c(params):
    """A CharacterLine with the values of a filled linea_charline_params."""
    from .bspline import CharacterLine  # bspline.py imports this module
    if params.extra_limiting_count:
        raise invalid_argument("index", "the entry has %d more limiting lines, which "
                               "CharacterLine does not hold" % params.extra_limiting_count)
    initial = _points(params.initial, params.initial_count) if params.initial else None
    targets = [CharacterLine.Target(_points(t.points, t.count),
                                    _points(t.initial, t.initial_count) if t.initial else None)
               for t in (params.extra_targets[k] for k in range(params.extra_target_count))]
    fields = {name: getattr(params, name) for name in CharacterLine._FIELDS}
    fields["law"] = CharlineLaw(fields["law"])
    fields["tangency"] = CharlineTangency(fields["tangency"])
    fields["knots_auto"] = bool(fields["knots_auto"])
    fields["sliding"] = bool(fields["sliding"])
    return CharacterLine(_points(params.target, params.target_count),
                         _points(params.limiting, params.limiting_count), initial=initial,
                         targets=targets, **fields)


class BSplineHistory(_history.EntryHistory):
    """The history of a BSpline, oldest entry first: len(), indexing and iteration give
    FeatureInfo records (kind HistoryKind.CHARACTER_LINE or VERTEX_MOVE); the methods
    change an entry and regenerate the surface. A change that cannot be made raises and
    leaves the surface as it was."""

    _PREFIX = "linea_bspline"

    def control_point(self, index):
        """The (i, j) a control-point move entry moves (of the net just before it)."""
        i, j = c_int32(), c_int32()
        self._call("feature_control_point", _index(index, len(self)), byref(i), byref(j))
        return i.value, j.value

    def params(self, index):
        """The CharacterLine of a character-line entry, ready to change and pass to edit()."""
        room = ctypes.create_string_buffer(ctypes.sizeof(_capi.linea_charline_params) + 256)
        params = _capi.linea_charline_params.from_buffer(room)
        self._call("feature_params", _index(index, len(self)), byref(params))
        return _line_from_c(params)

    def edit(self, index, line):
        """Replaces the CharacterLine of a character-line entry and regenerates; returns
        the line's CharlineReport. A line that does not fit raises InvalidArgumentError
        with its `.diagnostics`; later entries that no longer fit are marked
        EntryState.FAILED."""
        from .bspline import CharacterLine
        if not isinstance(line, CharacterLine):
            raise invalid_argument("line", "must be a CharacterLine")
        params, keep = line.to_c()
        report = _records.sized(_capi.linea_charline_report)
        lines = (_capi.linea_charline_line_report * line.line_count)()
        report.lines, report.line_capacity = lines, line.line_count
        self._set_params(index, params, byref(report))
        return _records.charline_report(report)


def move_control_point(surface, i, j, position):
    vector, count = _arrays.doubles(position, 3, "position")
    if count != 1:
        raise invalid_argument("position", "needs 3 coordinates")
    call("linea_bspline_move_control_point", surface, i, j, vector)


def undo_count(surface):
    return _history.undo_count("linea_bspline", surface)
