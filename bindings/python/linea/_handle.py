"""The base of every object that owns a Linea handle: close(), with-blocks and a finalizer."""
import weakref


class Handle:
    """Owns one C handle, released by close(), at the end of a with-block, or when the
    object is collected. A closed object passes NULL, which Linea answers with
    InvalidHandleError."""

    _release = None  # the C release function, set by each subclass

    def __init__(self, pointer):
        self._pointer = pointer
        self._finalizer = weakref.finalize(self, type(self)._release, pointer)

    @property
    def _as_parameter_(self):
        # ctypes passes the object itself as its C handle.
        return self._pointer if self._finalizer.alive else type(self._pointer)()

    @property
    def closed(self):
        """True once the handle is released."""
        return not self._finalizer.alive

    def close(self):
        """Releases the handle now (a second close does nothing)."""
        self._finalizer()

    def __enter__(self):
        return self

    def __exit__(self, *exc_info):
        self.close()
        return False
