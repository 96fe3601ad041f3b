"""Shared test setup: hides numpy when LINEA_TEST_HIDE_NUMPY=1, and small meshes made in code."""
import os
import sys

import pytest

if os.environ.get("LINEA_TEST_HIDE_NUMPY") == "1":
    # `import numpy` now raises ImportError, as on a machine without it.
    sys.modules["numpy"] = None

SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
HEADER = os.environ.get("LINEA_HEADER", os.path.join(SOURCE_DIR, "include", "linea", "linea.h"))


def plain(value):
    """A result as nested Python lists of floats/ints, whichever array type it came as."""
    if hasattr(value, "tolist"):
        return value.tolist()
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    return value


def grid(nx, ny, height=lambda i, j: 0.0):
    """A height field on (nx+1) x (ny+1) vertices with unit spacing; vertex (i, j) has
    index j * (nx + 1) + i. Returns (positions, faces) as lists."""
    positions = [[float(i), float(j), height(i, j)] for j in range(ny + 1) for i in range(nx + 1)]
    faces = []
    for j in range(ny):
        for i in range(nx):
            a = j * (nx + 1) + i
            faces.append([a, a + 1, a + nx + 2, a + nx + 1])
    return positions, faces


def cube():
    """The cube [-1, 1]^3 as 6 outward-oriented quads: (positions, faces)."""
    positions = [[1.0 if k & 1 else -1.0, 1.0 if k & 2 else -1.0, 1.0 if k & 4 else -1.0]
                 for k in range(8)]
    faces = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]]
    return positions, faces


# The rib of docs/sweep-features.md: on an 11 x 7 grid, along row 3 from column 2 to 8.
GRID_NX, GRID_NY = 10, 6
ROW3 = list(range(3 * 11 + 2, 3 * 11 + 9))
TENT = [[-0.3, 0, 0], [-0.15, 0, 0.4], [0.15, 0, 0.4], [0.3, 0, 0]]


@pytest.fixture
def flat_grid():
    import linea
    positions, faces = grid(GRID_NX, GRID_NY)
    with linea.Surface.from_arrays(positions, faces) as surface:
        yield surface, positions, faces
