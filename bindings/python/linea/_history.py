"""What the history of a Surface and that of a BSpline do alike: the same C calls with
the prefix of their handle (linea_surface_feature_* or linea_bspline_feature_*)."""
import collections
from ctypes import byref, c_size_t

from . import _capi, _records
from .enums import EntryState, FeatureClass, HistoryKind
from .errors import call, invalid_argument
from .sweep import Diagnostics, _insert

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


class EntryHistory:
    """The entries of a surface's history, oldest first; a subclass names its handle's C
    calls with _PREFIX ("linea_surface" or "linea_bspline") and adds what only its
    entries have (their parameters and edit)."""

    _PREFIX = None

    def __init__(self, surface):
        self._surface = surface

    def _call(self, what, *args):
        """Calls <_PREFIX>_<what> on the surface and raises on failure."""
        call("%s_%s" % (self._PREFIX, what), self._surface, *args)

    def __len__(self):
        count = c_size_t()
        self._call("feature_count", byref(count))
        return count.value

    def __getitem__(self, index):
        info = _records.sized(_capi.linea_feature_info)
        self._call("feature_info", _index(index, len(self)), byref(info))
        return FeatureInfo(info.id, HistoryKind(info.kind), FeatureClass(info.feature_class),
                           EntryState(info.state), info.diagnostic_count, info.vertex_count,
                           info.added_vertex_count, info.removed_vertex_count,
                           info.added_face_count, info.removed_face_count,
                           tuple(info.position), info.sharpness)

    def __iter__(self):
        return iter([self[i] for i in range(len(self))])

    def diagnostics(self, index):
        """Why an entry failed (a Diagnostics list, empty unless it failed)."""
        diagnostics = _capi.linea_diagnostics()
        self._call("feature_diagnostics", _index(index, len(self)), byref(diagnostics))
        return Diagnostics(diagnostics)

    def _set_params(self, index, params, *more):
        """<_PREFIX>_feature_set_params(surface, index, params, *more, diagnostics); a
        refusal raises InvalidArgumentError with the diagnostics as `.diagnostics`."""
        _insert(self._PREFIX + "_feature_set_params", self._surface, _index(index, len(self)),
                byref(params), *more)

    def suppress(self, index, suppressed=True):
        """Switches an entry off (or back on with suppressed=False) and regenerates."""
        self._call("feature_suppress", _index(index, len(self)), int(bool(suppressed)))

    def restore(self, index):
        """Switches a suppressed entry back on."""
        self.suppress(index, False)

    def delete(self, index):
        """Deletes an entry from the history and regenerates."""
        self._call("feature_delete", _index(index, len(self)))

    def move(self, index, to):
        """Moves an entry to position `to` of the history and regenerates."""
        count = len(self)
        self._call("feature_move", _index(index, count), _index(to, count, "to"))


def undo_count(prefix, surface):
    """The undo and redo steps of a surface through <prefix>_undo_count."""
    undo, redo = c_size_t(), c_size_t()
    call(prefix + "_undo_count", surface, byref(undo), byref(redo))
    return UndoCounts(undo.value, redo.value)
