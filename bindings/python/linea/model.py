"""The feature model of a surface: its history of features, edits, undo/redo and model files."""
import collections
from ctypes import byref, c_size_t

from . import _arrays, _capi, _records
from .enums import EntryState, FeatureClass, HistoryKind
from .errors import InvalidArgumentError, call, check, invalid_argument
from .sweep import Diagnostics, Sweep

UndoCounts = collections.namedtuple("UndoCounts", "undo redo")
FeatureInfo = collections.namedtuple("FeatureInfo", [
    "id", "kind", "feature_class", "state", "diagnostic_count", "vertex_count",
    "added_vertex_count", "removed_vertex_count", "added_face_count", "removed_face_count",
    "position", "sharpness"])
FeatureInfo.__doc__ = """One history entry: its stable id, HistoryKind, FeatureClass (of a
sweep), EntryState, how many diagnostics explain a failure, the vertices it names, what its
edit added and removed, and a control-point move's position or a crease's sharpness."""


def _index(index, count, parameter="index"):
    """A Python index (negative from the end) as the C API's 0-based entry index."""
    if not isinstance(index, int):
        raise invalid_argument(parameter, "%r is not an entry index" % (index,))
    return index + count if index < 0 else index


class History:
    """The history of a Surface, oldest entry first: len(), indexing and iteration give
    FeatureInfo records; the methods change an entry and regenerate the surface. A
    change that cannot be made raises and leaves the surface as it was."""

    def __init__(self, surface):
        self._surface = surface

    def __len__(self):
        count = c_size_t()
        call("linea_surface_feature_count", self._surface, byref(count))
        return count.value

    def __getitem__(self, index):
        info = _records.sized(_capi.linea_feature_info)
        call("linea_surface_feature_info", self._surface, _index(index, len(self)), byref(info))
        return FeatureInfo(info.id, HistoryKind(info.kind), FeatureClass(info.feature_class),
                           EntryState(info.state), info.diagnostic_count, info.vertex_count,
                           info.added_vertex_count, info.removed_vertex_count,
                           info.added_face_count, info.removed_face_count,
                           tuple(info.position), info.sharpness)

    def __iter__(self):
        return iter([self[i] for i in range(len(self))])

    def vertices(self, index):
        """The vertices an entry names, as indices of the mesh just before it (-1: gone)."""
        index = _index(index, len(self))
        n = self[index].vertex_count
        buffer = _arrays.out_int32s(n)
        call("linea_surface_feature_vertices", self._surface, index, buffer, n)
        return _arrays.result(buffer, n)

    def params(self, index):
        """The Sweep of a sweep entry, ready to change and pass to edit()."""
        params = _capi.linea_sweep_params()
        call("linea_surface_feature_params", self._surface, _index(index, len(self)),
             byref(params))
        return Sweep.from_c(params)

    def diagnostics(self, index):
        """Why an entry failed (a Diagnostics list, empty unless it failed)."""
        diagnostics = _capi.linea_diagnostics()
        call("linea_surface_feature_diagnostics", self._surface, _index(index, len(self)),
             byref(diagnostics))
        return Diagnostics(diagnostics)

    def edit(self, index, feature):
        """Replaces the Sweep of a sweep entry and regenerates. A feature that does not
        fit raises InvalidArgumentError with its `.diagnostics`; later entries that no
        longer fit are marked EntryState.FAILED."""
        if not isinstance(feature, Sweep):
            raise invalid_argument("feature", "must be a Sweep")
        params, keep = feature.to_c()
        diagnostics = _capi.linea_diagnostics()
        status = _capi.linea_surface_feature_set_params(
            self._surface, _index(index, len(self)), byref(params), byref(diagnostics))
        with Diagnostics(diagnostics) as found:
            try:
                check(status, "linea_surface_feature_set_params")
            except InvalidArgumentError as error:
                error.diagnostics = list(found) if diagnostics else []
                raise

    def suppress(self, index, suppressed=True):
        """Switches an entry off (or back on with suppressed=False) and regenerates."""
        call("linea_surface_feature_suppress", self._surface, _index(index, len(self)),
             int(bool(suppressed)))

    def restore(self, index):
        """Switches a suppressed entry back on."""
        self.suppress(index, False)

    def delete(self, index):
        """Deletes an entry from the history and regenerates."""
        call("linea_surface_feature_delete", self._surface, _index(index, len(self)))

    def move(self, index, to):
        """Moves an entry to position `to` of the history and regenerates."""
        count = len(self)
        call("linea_surface_feature_move", self._surface, _index(index, count),
             _index(to, count, "to"))


def move_vertex(surface, vertex, position):
    vector, count = _arrays.doubles(position, 3, "position")
    if count != 1:
        raise invalid_argument("position", "needs 3 coordinates")
    call("linea_surface_move_vertex", surface, vertex, vector)


def undo_count(surface):
    undo, redo = c_size_t(), c_size_t()
    call("linea_surface_undo_count", surface, byref(undo), byref(redo))
    return UndoCounts(undo.value, redo.value)

