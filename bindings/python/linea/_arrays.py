"""Arrays in and out of the C ABI: numpy arrays when numpy is importable, lists otherwise."""
import ctypes
from ctypes import c_double, c_int32

from .errors import invalid_argument

try:
    import numpy
except ImportError:  # plain lists then
    numpy = None

HAVE_NUMPY = numpy is not None


def _flatten(values, parameter):
    """The numbers of a flat or nested sequence (or numpy array), flat, in order."""
    if numpy is not None and isinstance(values, numpy.ndarray):
        return values.reshape(-1).tolist()
    flat = []
    for item in values:
        if isinstance(item, (int, float)) or (numpy is not None and numpy.isscalar(item)):
            flat.append(item)
        elif hasattr(item, "__iter__"):
            flat.extend(_flatten(item, parameter))
        else:
            raise invalid_argument(parameter, "%r is not a number" % (item,))
    return flat


def doubles(values, width, parameter, allow_none=False):
    """A C double array of `values` (n by `width`, flat or nested) and n, the row count."""
    if values is None:
        if allow_none:
            return None, 0
        raise invalid_argument(parameter, "is required")
    flat = _flatten(values, parameter)
    if len(flat) % width != 0:
        raise invalid_argument(parameter, "%d numbers is not a whole number of %d-vectors"
                               % (len(flat), width))
    try:
        return (c_double * len(flat))(*flat), len(flat) // width
    except TypeError:
        raise invalid_argument(parameter, "holds something that is not a number") from None


def int32s(values, parameter, allow_none=False):
    """A C int32_t array of the integers in `values` (flat or nested) and its length."""
    if values is None:
        if allow_none:
            return None, 0
        raise invalid_argument(parameter, "is required")
    flat = _flatten(values, parameter)
    for value in flat:
        if isinstance(value, float) and not value.is_integer():
            raise invalid_argument(parameter, "%r is not an integer index" % (value,))
    try:
        return (c_int32 * len(flat))(*[int(v) for v in flat]), len(flat)
    except (TypeError, OverflowError):
        raise invalid_argument(parameter, "holds something that is not a 32-bit integer") \
            from None


def out_doubles(count, width=1):
    """A zeroed C double buffer for `count` rows of `width` (at least one element)."""
    return (c_double * max(1, count * width))()


def out_int32s(count, width=1):
    """A zeroed C int32_t buffer for `count` rows of `width` (at least one element)."""
    return (c_int32 * max(1, count * width))()


def result(buffer, count, width=1):
    """The first `count` rows of a C buffer: an (count, width) numpy array (count for
    width 1), or a list of numbers / of lists of `width` numbers."""
    total = count * width
    if numpy is not None:
        array = numpy.ctypeslib.as_array(buffer)[:total].copy()
        return array if width == 1 else array.reshape(count, width)
    flat = buffer[:total]
    if width == 1:
        return flat
    return [flat[i:i + width] for i in range(0, total, width)]


def vector(buffer):
    """A short fixed vector (a point, a normal): a numpy array or a list."""
    return result(buffer, len(buffer))


def pointer(buffer, ctype):
    """A C pointer to a buffer made here, or NULL for None."""
    return ctypes.cast(buffer, ctypes.POINTER(ctype)) if buffer is not None else None
