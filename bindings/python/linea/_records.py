"""Read-only records (named tuples) of the C result structs, without their struct_size."""
import collections
import ctypes

from . import _capi


def _record_type(name, struct):
    fields = [field for field, _ in struct._fields_ if field != "struct_size"]
    return collections.namedtuple(name, fields)


SurfaceInfo = _record_type("SurfaceInfo", _capi.linea_surface_info)
EditSummary = _record_type("EditSummary", _capi.linea_edit_summary)
CharlineReport = _record_type("CharlineReport", _capi.linea_charline_report)
FieldStatistics = _record_type("FieldStatistics", _capi.linea_field_statistics)


def from_struct(record_type, struct):
    """The record of a filled C struct."""
    return record_type(*(getattr(struct, field) for field in record_type._fields))


def sized(struct_type):
    """An output struct with struct_size set, as the C API asks."""
    struct = struct_type()
    struct.struct_size = ctypes.sizeof(struct_type)
    return struct

