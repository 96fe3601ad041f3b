"""LineaError and one subclass per linea_status, raised with the library's message."""
from . import _capi
from .enums import Status


class LineaError(Exception):
    """A Linea call failed. `status` is the Status, `message` Linea's sentence naming the
    parameter at fault, `function` the C function that failed; nothing was changed."""

    status = None

    def __init__(self, message, status=None, function=None):
        super().__init__(message)
        self.message = message
        if status is not None:
            known = status in Status._value2member_map_
            self.status = Status(status) if known else status
        self.function = function
        self.diagnostics = []

    def __str__(self):
        name = "LINEA_" + self.status.name if isinstance(self.status, Status) \
            else "status %s" % self.status
        prefix = "%s: " % self.function if self.function else ""
        return "%s%s: %s" % (prefix, name, self.message)


class InvalidArgumentError(LineaError, ValueError):
    """A parameter is missing, NaN, out of its range, or inconsistent; a refused
    feature also carries its `diagnostics`."""
    status = Status.ERROR_INVALID_ARGUMENT


class InvalidHandleError(LineaError):
    """A handle is closed, released, or of another kind."""
    status = Status.ERROR_INVALID_HANDLE


class InvalidMeshError(LineaError, ValueError):
    """The mesh is not a valid 2-manifold polygon mesh."""
    status = Status.ERROR_INVALID_MESH


class FileError(LineaError):
    """A file cannot be opened, read or written (LINEA_ERROR_IO)."""
    status = Status.ERROR_IO


class ParseError(LineaError, ValueError):
    """A file is malformed; the message gives the line."""
    status = Status.ERROR_PARSE


class UnsupportedError(LineaError):
    """A valid request Linea does not support (e.g. a file extension)."""
    status = Status.ERROR_UNSUPPORTED


class BufferTooSmallError(LineaError):
    """A buffer is smaller than the count asked for."""
    status = Status.ERROR_BUFFER_TOO_SMALL


class OutOfRangeError(LineaError, IndexError):
    """An index or level is outside what exists."""
    status = Status.ERROR_OUT_OF_RANGE


class OutOfMemoryError(LineaError, MemoryError):
    """An allocation failed."""
    status = Status.ERROR_OUT_OF_MEMORY


class CancelledError(LineaError):
    """A progress callback asked to stop."""
    status = Status.ERROR_CANCELLED


class InternalError(LineaError):
    """A bug in Linea; please report the message."""
    status = Status.ERROR_INTERNAL


ERROR_CLASSES = {cls.status: cls for cls in (
    InvalidArgumentError, InvalidHandleError, InvalidMeshError, FileError, ParseError,
    UnsupportedError, BufferTooSmallError, OutOfRangeError, OutOfMemoryError, CancelledError,
    InternalError)}


def error_for(status, message, function=None):
    """The exception for a failed status."""
    cls = ERROR_CLASSES.get(status, LineaError)
    return cls(message, status if cls is LineaError else None, function)


def check(status, function=None):
    """Raises the exception of a failed call, with the thread's last error message."""
    if status != Status.OK:
        message = _capi.linea_last_error_message().decode("utf-8", "replace")
        raise error_for(status, message, function)


def call(name, *args):
    """Calls the C function `name` and raises on failure."""
    check(getattr(_capi, name)(*args), name)


def invalid_argument(parameter, sentence):
    """The error Linea itself would give for a bad parameter found on the Python side."""
    return InvalidArgumentError("%s: %s" % (parameter, sentence))


def enum_argument(enum_class, value, parameter):
    """`value` as a member of `enum_class`, or the InvalidArgumentError naming `parameter`."""
    try:
        return enum_class(value)
    except ValueError:
        names = ", ".join(member.name for member in enum_class)
        raise invalid_argument(parameter, "%r is not a %s (one of %s)"
                               % (value, enum_class.__name__, names)) from None
