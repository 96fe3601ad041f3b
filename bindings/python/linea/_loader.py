"""Finds and loads liblinea.so: LINEA_LIBRARY, then the installed layout, then the system."""
import ctypes
import ctypes.util
import os

# The ABI major version this binding was written for: the SONAME's number.
ABI_MAJOR = 0
SONAME = "liblinea.so.%d" % ABI_MAJOR

_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))


def _installed_candidates():
    """Library paths of the installed layout: next to the package, then the
    prefix's library directory recorded at install time (see CMakeLists.txt)."""
    yield os.path.join(_PACKAGE_DIR, SONAME)
    try:
        from . import _install_layout  # written by `cmake --install` only
    except ImportError:
        return
    yield os.path.normpath(os.path.join(_PACKAGE_DIR, _install_layout.LIBRARY_FROM_PACKAGE))


def candidates():
    """Where the library is looked for, in order (for error messages and tests)."""
    found = []
    explicit = os.environ.get("LINEA_LIBRARY")
    if explicit:
        return [explicit]
    found.extend(path for path in _installed_candidates() if os.path.exists(path))
    system = ctypes.util.find_library("linea")
    if system:
        found.append(system)
    return found


def load():
    """Loads the first library that opens; raises ImportError naming every place tried."""
    tried = []
    for path in candidates():
        try:
            return ctypes.CDLL(path), path
        except OSError as error:
            tried.append("%s (%s)" % (path, error))
    where = "; ".join(tried) if tried else "nowhere: LINEA_LIBRARY is unset, no %s next to the " \
        "package and ctypes.util.find_library('linea') found nothing" % SONAME
    raise ImportError("linea: cannot load the Linea library, tried " + where)
