"""The feature model of a B-spline surface: its history of character lines and control-point
moves, edits, undo/redo and model files."""
import ctypes
from ctypes import byref, c_int32, c_size_t

from . import _arrays, _capi, _records
from .enums import CharlineLaw, CharlineTangency, EntryState, FeatureClass, HistoryKind
from .errors import InvalidArgumentError, call, check, invalid_argument
from .model import FeatureInfo, UndoCounts, _index
from .sweep import Diagnostics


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


class BSplineHistory:
    """The history of a BSpline, oldest entry first: len(), indexing and iteration give
    FeatureInfo records (kind HistoryKind.CHARACTER_LINE or VERTEX_MOVE); the methods
    change an entry and regenerate the surface. A change that cannot be made raises and
    leaves the surface as it was."""

    def __init__(self, surface):
        self._surface = surface

    def __len__(self):
        count = c_size_t()
        call("linea_bspline_feature_count", self._surface, byref(count))
        return count.value

    def __getitem__(self, index):
        info = _records.sized(_capi.linea_feature_info)
        call("linea_bspline_feature_info", self._surface, _index(index, len(self)), byref(info))
        return FeatureInfo(info.id, HistoryKind(info.kind), FeatureClass(info.feature_class),
                           EntryState(info.state), info.diagnostic_count, info.vertex_count,
                           info.added_vertex_count, info.removed_vertex_count,
                           info.added_face_count, info.removed_face_count,
                           tuple(info.position), info.sharpness)

    def __iter__(self):
        return iter([self[i] for i in range(len(self))])

    def control_point(self, index):
        """The (i, j) a control-point move entry moves (of the net just before it)."""
        i, j = c_int32(), c_int32()
        call("linea_bspline_feature_control_point", self._surface, _index(index, len(self)),
             byref(i), byref(j))
        return i.value, j.value

    def params(self, index):
        """The CharacterLine of a character-line entry, ready to change and pass to edit()."""
        room = ctypes.create_string_buffer(ctypes.sizeof(_capi.linea_charline_params) + 256)
        params = _capi.linea_charline_params.from_buffer(room)
        call("linea_bspline_feature_params", self._surface, _index(index, len(self)),
             byref(params))
        return _line_from_c(params)

    def diagnostics(self, index):
        """Why an entry failed (a Diagnostics list, empty unless it failed)."""
        diagnostics = _capi.linea_diagnostics()
        call("linea_bspline_feature_diagnostics", self._surface, _index(index, len(self)),
             byref(diagnostics))
        return Diagnostics(diagnostics)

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
        diagnostics = _capi.linea_diagnostics()
        status = _capi.linea_bspline_feature_set_params(
            self._surface, _index(index, len(self)), byref(params), byref(report),
            byref(diagnostics))
        with Diagnostics(diagnostics) as found:
            try:
                check(status, "linea_bspline_feature_set_params")
            except InvalidArgumentError as error:
                error.diagnostics = list(found) if diagnostics else []
                raise
        return _records.charline_report(report)

    def suppress(self, index, suppressed=True):
        """Switches an entry off (or back on with suppressed=False) and regenerates."""
        call("linea_bspline_feature_suppress", self._surface, _index(index, len(self)),
             int(bool(suppressed)))

    def restore(self, index):
        """Switches a suppressed entry back on."""
        self.suppress(index, False)

    def delete(self, index):
        """Deletes an entry from the history and regenerates."""
        call("linea_bspline_feature_delete", self._surface, _index(index, len(self)))

    def move(self, index, to):
        """Moves an entry to position `to` of the history and regenerates."""
        count = len(self)
        call("linea_bspline_feature_move", self._surface, _index(index, count),
             _index(to, count, "to"))


def move_control_point(surface, i, j, position):
    vector, count = _arrays.doubles(position, 3, "position")
    if count != 1:
        raise invalid_argument("position", "needs 3 coordinates")
    call("linea_bspline_move_control_point", surface, i, j, vector)


def undo_count(surface):
    undo, redo = c_size_t(), c_size_t()
    call("linea_bspline_undo_count", surface, byref(undo), byref(redo))
    return UndoCounts(undo.value, redo.value)
