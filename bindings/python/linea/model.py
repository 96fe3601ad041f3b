"""The feature model of a surface: its history of features, edits, undo/redo and model files."""
from ctypes import byref

from . import _arrays, _capi, _history
from ._history import FeatureInfo, UndoCounts, _index  # noqa: F401 (linea exports the first two from here)
from .errors import call, invalid_argument
from .sweep import Sweep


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
        """The Sweep of a sweep entry, ready to change and pass to edit()."""
        params = _capi.linea_sweep_params()
        self._call("feature_params", _index(index, len(self)), byref(params))
        return Sweep.from_c(params)

    def edit(self, index, feature):
        """Replaces the Sweep of a sweep entry and regenerates. A feature that does not
        fit raises InvalidArgumentError with its `.diagnostics`; later entries that no
        longer fit are marked EntryState.FAILED."""
        if not isinstance(feature, Sweep):
            raise invalid_argument("feature", "must be a Sweep")
        params, keep = feature.to_c()
        self._set_params(index, params)


def move_vertex(surface, vertex, position):
    vector, count = _arrays.doubles(position, 3, "position")
    if count != 1:
        raise invalid_argument("position", "needs 3 coordinates")
    call("linea_surface_move_vertex", surface, vertex, vector)


def undo_count(surface):
    return _history.undo_count("linea_surface", surface)
