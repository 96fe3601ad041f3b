"""Linea for Python: styling features on subdivision and B-spline surfaces, over the C ABI.

    import linea
    with linea.Surface.from_file("model.obj") as surface:
        surface.refine(2)
        print(surface.info())
"""
from . import _capi
from ._arrays import HAVE_NUMPY
from ._records import CharlineReport, EditSummary, FieldStatistics, SurfaceInfo
from .bspline import BSpline, BSplineCounts, BSplinePoint, CharacterLine
from .bspline_model import BSplineHistory
from .enums import (Behaviour, Boundary, CharlineLaw, CharlineStop, CharlineTangency,
                    EntryState, FeatureClass, Field, HistoryKind, PatternKind, PortionLaw, Scheme,
                    SectionKind, Status)
from .errors import (BufferTooSmallError, CancelledError, FileError, InternalError,
                     InvalidArgumentError, InvalidHandleError, InvalidMeshError, LineaError,
                     OutOfMemoryError, OutOfRangeError, ParseError, UnsupportedError)
from .fields import LightLine, Principal
from .model import FeatureInfo, History, UndoCounts
from .surface import LevelCounts, LimitPoint, Surface
from .sweep import Diagnostic, Diagnostics, Edit, Portion, Rotation, Sweep, Translation

__all__ = [
    "BSpline", "BSplineCounts", "BSplineHistory", "BSplinePoint", "Behaviour", "Boundary", "BufferTooSmallError",
    "CancelledError", "CharacterLine", "CharlineLaw", "CharlineReport", "CharlineStop",
    "CharlineTangency", "Diagnostic", "Diagnostics", "Edit", "EditSummary", "EntryState",
    "FeatureClass", "FeatureInfo", "Field", "FieldStatistics", "FileError", "HAVE_NUMPY", "History",
    "HistoryKind", "InternalError", "InvalidArgumentError", "InvalidHandleError",
    "InvalidMeshError", "LevelCounts", "LightLine", "LimitPoint", "LineaError", "OutOfMemoryError",
    "OutOfRangeError", "ParseError", "PatternKind", "Portion", "PortionLaw", "Principal",
    "Rotation",
    "Scheme", "SectionKind", "Status", "Surface", "SurfaceInfo", "Sweep", "Translation",
    "UndoCounts", "UnsupportedError", "library_path", "status_name", "version",
    "version_number",
]

#: The path of the liblinea.so this package loaded.
library_path = _capi.library_path


def version():
    """The loaded library's version, "MAJOR.MINOR.PATCH"."""
    return _capi.linea_version().decode()


def version_number():
    """The loaded library's version as major * 10000 + minor * 100 + patch."""
    return _capi.linea_version_number()


def status_name(status):
    """The C name of a status, e.g. "LINEA_ERROR_PARSE"."""
    return _capi.linea_status_name(int(status)).decode()


if version_number() // 10000 != _capi._loader.ABI_MAJOR:
    raise ImportError("linea: %s has ABI %d, this package speaks ABI %d"
                      % (library_path, version_number() // 10000, _capi._loader.ABI_MAJOR))
