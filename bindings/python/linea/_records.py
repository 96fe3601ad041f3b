"""Read-only records (named tuples) of the C result structs, without their struct_size."""
import collections
import ctypes

from . import _capi


def _record_type(name, struct):
    fields = [field for field, _ in struct._fields_ if field != "struct_size"]
    return collections.namedtuple(name, fields)


SurfaceInfo = _record_type("SurfaceInfo", _capi.linea_surface_info)
EditSummary = _record_type("EditSummary", _capi.linea_edit_summary)
# The report's `lines` is a tuple of CharlineLineReport, one per line (the target
# lines in order, then the limiting line); the buffer's capacity is not part of it.
CharlineLineReport = _record_type("CharlineLineReport", _capi.linea_charline_line_report)
CharlineReport = collections.namedtuple(
    "CharlineReport", [field for field, _ in _capi.linea_charline_report._fields_
                       if field not in ("struct_size", "line_capacity")])
FieldStatistics = _record_type("FieldStatistics", _capi.linea_field_statistics)


def from_struct(record_type, struct):
    """The record of a filled C struct."""
    return record_type(*(getattr(struct, field) for field in record_type._fields))


def sized(struct_type):
    """An output struct with struct_size set, as the C API asks."""
    struct = struct_type()
    struct.struct_size = ctypes.sizeof(struct_type)
    return struct



def charline_report(struct):
    """The CharlineReport of a filled linea_charline_report, with its per-line entries."""
    values = {field: getattr(struct, field) for field in CharlineReport._fields if field != "lines"}
    count = min(max(struct.line_count, 0), struct.line_capacity) if struct.lines else 0
    values["lines"] = tuple(from_struct(CharlineLineReport, struct.lines[k]) for k in range(count))
    return CharlineReport(**values)
