"""Field, light-line and picture options and results shared by Surface and BSpline."""
import collections
import ctypes
from ctypes import byref, c_size_t

from . import _arrays, _capi, _records
from .enums import Field
from .errors import call, enum_argument, invalid_argument

#: Principal curvatures k1 >= k2 and their unit directions (arrays per vertex, or one point's).
Principal = collections.namedtuple("Principal", "k1 k2 direction1 direction2")
#: One light line: its points (m by 3) and whether the last point joins the first.
LightLine = collections.namedtuple("LightLine", "points closed")


def _surface_pointer(value, parameter):
    """The C handle of a Surface given as `reference` (None for NULL)."""
    from .surface import Surface  # surface.py imports this module
    if value is None:
        return _capi.linea_surface()
    if not isinstance(value, Surface):
        raise invalid_argument(parameter, "must be a Surface")
    return value._as_parameter_


def _fill(struct, options, what):
    """Sets the fields of `struct` named by the keyword `options`, converted to C."""
    names = {name for name, _ in struct._fields_} - {"struct_size"}
    for name, value in options.items():
        if name not in names:
            raise invalid_argument(name, "is not %s (one of %s)" % (what, ", ".join(sorted(names))))
        if name == "field":
            value = int(enum_argument(Field, value, "field"))
        elif name == "reference":
            value = _surface_pointer(value, name)
        elif isinstance(getattr(struct, name), ctypes.Array):
            vector, count = _arrays.doubles(value, 3, name)
            if count != 1:
                raise invalid_argument(name, "needs 3 coordinates")
            value = vector
        elif isinstance(value, bool):
            value = int(value)
        setattr(struct, name, value)
    return struct


def render_options(options):
    """A linea_render_options with Linea's defaults and the given keyword fields."""
    struct = _capi.linea_render_options()
    call("linea_render_options_init", byref(struct))
    return _fill(struct, options, "a render option")


def field_options(field, options):
    """A linea_field_options for `field` with Linea's defaults and the given keywords."""
    struct = _capi.linea_field_options()
    call("linea_field_options_init", byref(struct))
    struct.field = int(enum_argument(Field, field, "field"))
    return _fill(struct, options, "a field option")


def statistics(function, *args):
    """Calls a linea_*_field_statistics function (its last argument the struct) and
    returns the FieldStatistics."""
    struct = _records.sized(_capi.linea_field_statistics)
    call(function, *args, byref(struct))
    return _records.from_struct(_records.FieldStatistics, struct)


def light_lines(function, *args):
    """Calls a linea_*_light_lines function twice (count, then copy) with `args` its
    leading arguments, and returns the list of LightLine."""
    point_count, line_count = c_size_t(), c_size_t()
    call(function, *args, byref(point_count), byref(line_count), None, 0, None, None, 0)
    points_n, lines_n = point_count.value, line_count.value
    points = _arrays.out_doubles(points_n, 3)
    sizes, closed = _arrays.out_int32s(lines_n), _arrays.out_int32s(lines_n)
    call(function, *args, byref(point_count), byref(line_count), points, points_n, sizes,
         closed, lines_n)
    every_point = _arrays.result(points, points_n, 3)
    lines, start = [], 0
    for index in range(lines_n):
        size = sizes[index]
        lines.append(LightLine(every_point[start:start + size], bool(closed[index])))
        start += size
    return lines
