"""Results are numpy arrays when numpy is importable and plain lists otherwise."""
import os

import linea

from conftest import grid


def test_the_array_type_follows_numpy(flat_grid):
    surface, positions, _ = flat_grid
    result = surface.positions()
    if os.environ.get("LINEA_TEST_HIDE_NUMPY") == "1":
        assert not linea.HAVE_NUMPY
        assert isinstance(result, list) and isinstance(result[0], list)
        assert result == positions
    else:
        if os.environ.get("LINEA_TEST_EXPECT_NUMPY") == "1":
            assert linea.HAVE_NUMPY, "python3-numpy is not installed"
        if linea.HAVE_NUMPY:
            import numpy
            assert isinstance(result, numpy.ndarray)
            assert result.shape == (77, 3) and result.dtype == numpy.float64
            assert result.tolist() == positions


def test_numpy_arrays_are_accepted_as_input():
    try:
        import numpy
    except ImportError:
        return  # the list path is the rest of the suite
    positions, faces = grid(3, 2)
    with linea.Surface.from_arrays(numpy.array(positions), numpy.array(faces, dtype=numpy.int64)) \
            as surface:
        assert surface.info().face_count == 6
        assert surface.faces() == faces
