"""The feature model of a surface: its history of features, edits, undo/redo and model files."""
from ctypes import byref

import ctypes

from . import _arrays, _capi, _history, _records
from ._history import FeatureInfo, UndoCounts, _index  # noqa: F401 (linea exports the first two from here)
from .bspline_model import _line_from_c
from .enums import HistoryKind
from .errors import call, invalid_argument
from .sweep import Sweep, _insert


def _charline_report(line):
    """A zeroed linea_charline_report with room for every line of `line`, and that room."""
    report = _records.sized(_capi.linea_charline_report)
    lines = (_capi.linea_charline_line_report * line.line_count)()
    report.lines, report.line_capacity = lines, line.line_count
    return report, lines


def _character_line(line):
    from .bspline import CharacterLine  # bspline.py imports bspline_model, which this module imports
    if not isinstance(line, CharacterLine):
        raise invalid_argument("line", "must be a CharacterLine")
    return line


class History(_history.EntryHistory):
    """The history of a Surface, oldest entry first: len(), indexing and iteration give
    FeatureInfo records; the methods change an entry and regenerate the surface. A
    change that cannot be made raises and leaves the surface as it was."""

    _PREFIX = "linea_surface"

    def vertices(self, index):
        """The vertices an entry names, as indices of the mesh just before it (-1: gone)."""
        index = _index(index, len(self))
        n = self[index].vertex_count
        buffer = _arrays.out_int32s(n)
        self._call("feature_vertices", index, buffer, n)
        return _arrays.result(buffer, n)

    def params(self, index):
        """The Sweep of a sweep entry, or the CharacterLine of a character-line entry,
        ready to change and pass to edit()."""
        index = _index(index, len(self))
        if self[index].kind == HistoryKind.CHARACTER_LINE:
            room = ctypes.create_string_buffer(ctypes.sizeof(_capi.linea_charline_params) + 256)
            line = _capi.linea_charline_params.from_buffer(room)
            self._call("feature_charline_params", index, byref(line))
            return _line_from_c(line)
        params = _capi.linea_sweep_params()
        self._call("feature_params", index, byref(params))
        return Sweep.from_c(params)

    def edit(self, index, feature):
        """Replaces the Sweep of a sweep entry, or the CharacterLine of a character-line
        entry (then returns the line's CharlineReport), and regenerates. A feature that
        does not fit raises InvalidArgumentError with its `.diagnostics`; later entries
        that no longer fit are marked EntryState.FAILED."""
        from .bspline import CharacterLine
        if isinstance(feature, CharacterLine):
            params, keep = feature.to_c()
            report, lines = _charline_report(feature)
            _insert("linea_surface_feature_set_charline_params", self._surface,
                    _index(index, len(self)), byref(params), byref(report))
            return _records.charline_report(report)
        if not isinstance(feature, Sweep):
            raise invalid_argument("feature", "must be a Sweep or a CharacterLine")
        params, keep = feature.to_c()
        self._set_params(index, params)


def apply_character_line(surface, line):
    params, keep = _character_line(line).to_c()
    report, lines = _charline_report(line)
    call("linea_surface_apply_character_line", surface, byref(params), byref(report))
    return _records.charline_report(report)


def move_vertex(surface, vertex, position):
    vector, count = _arrays.doubles(position, 3, "position")
    if count != 1:
        raise invalid_argument("position", "needs 3 coordinates")
    call("linea_surface_move_vertex", surface, vertex, vector)


def undo_count(surface):
    return _history.undo_count("linea_surface", surface)
