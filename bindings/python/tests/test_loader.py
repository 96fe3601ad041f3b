"""Where the package finds liblinea.so, and what it says when it cannot."""
import os
import subprocess
import sys

import linea

PACKAGE_PARENT = os.path.dirname(os.path.dirname(os.path.abspath(linea.__file__)))


def import_linea(**environment):
    env = dict(os.environ, PYTHONPATH=PACKAGE_PARENT, **environment)
    return subprocess.run([sys.executable, "-c", "import linea; print(linea.library_path)"],
                          env=env, capture_output=True, text=True)


def test_linea_library_is_used_when_set():
    result = import_linea(LINEA_LIBRARY=linea.library_path)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == linea.library_path


def test_a_missing_library_is_an_import_error_naming_the_path():
    result = import_linea(LINEA_LIBRARY="/nonexistent/liblinea.so.0")
    assert result.returncode != 0
    assert "ImportError: linea: cannot load the Linea library, tried /nonexistent/liblinea.so.0" \
        in result.stderr


def test_a_library_without_linea_symbols_is_refused():
    # libm opens fine but is not Linea.
    import ctypes.util
    libm = ctypes.util.find_library("m")
    result = import_linea(LINEA_LIBRARY=libm)
    assert result.returncode != 0
    assert "has no linea_version" in result.stderr
