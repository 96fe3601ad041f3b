"""Surface: a subdivision surface handle (arrays, files, creases, levels, limit, pictures)."""
import collections
import os
from ctypes import byref, c_double, c_size_t

from . import _arrays, _capi, _records
from . import fields as _fields
from . import model as _model
from . import sweep as _sweep
from ._handle import Handle
from .enums import Boundary, Scheme
from .errors import call, enum_argument, invalid_argument

LevelCounts = collections.namedtuple("LevelCounts", "vertex_count face_count face_vertex_count")
LimitPoint = collections.namedtuple("LimitPoint", "position du dv normal")


def _options(scheme, boundary):
    options = _capi.linea_surface_options()
    call("linea_surface_options_init", byref(options))
    if scheme is not None:
        options.scheme = int(enum_argument(Scheme, scheme, "scheme"))
    if boundary is not None:
        options.boundary = int(enum_argument(Boundary, boundary, "boundary"))
    return options


def _faces_to_c(faces):
    """face_sizes and face_vertices (C arrays) and their lengths from faces given as a
    list of vertex loops, or as an (n, k) integer array of n faces of k vertices."""
    if faces is None:
        raise invalid_argument("faces", "is required")
    if _arrays.numpy is not None and isinstance(faces, _arrays.numpy.ndarray) and faces.ndim == 2:
        loops = faces.tolist()
    else:
        loops = list(faces)
    sizes = []
    for index, loop in enumerate(loops):
        if not hasattr(loop, "__len__"):
            raise invalid_argument("faces[%d]" % index, "is not a sequence of vertex indices")
        sizes.append(len(loop))
    face_sizes, face_count = _arrays.int32s(sizes, "faces")
    face_vertices, face_vertex_count = _arrays.int32s(loops, "faces")
    return face_sizes, face_count, face_vertices, face_vertex_count


def _path(path):
    return os.fsencode(path)


class Surface(Handle):
    """A subdivision surface: a control mesh, its creases and its refined levels.

    Make one with Surface.from_arrays() or Surface.from_file(); use it in a with-block
    or call close() to release it early."""

    _release = _capi.linea_surface_release

    @classmethod
    def from_arrays(cls, positions, faces, scheme=None, boundary=None):
        """A surface from positions (n by 3, flat or nested) and faces (vertex loops)."""
        points, vertex_count = _arrays.doubles(positions, 3, "positions")
        face_sizes, face_count, face_vertices, face_vertex_count = _faces_to_c(faces)
        handle = _capi.linea_surface()
        call("linea_surface_create", byref(_options(scheme, boundary)), points, vertex_count,
             face_sizes, face_count, face_vertices, face_vertex_count, byref(handle))
        return cls(handle)

    @classmethod
    def from_file(cls, path, scheme=None, boundary=None):
        """A surface from an .obj (with OpenSubdiv's tags), .ply or .off file."""
        handle = _capi.linea_surface()
        call("linea_surface_create_from_file", _path(path), byref(_options(scheme, boundary)),
             byref(handle))
        return cls(handle)

    @classmethod
    def from_model(cls, path):
        """A surface from a model file (base mesh and history, docs/feature-model.md),
        its history regenerated."""
        handle = _capi.linea_surface()
        call("linea_surface_create_from_model", _path(path), byref(handle))
        return cls(handle)

    def clone(self):
        """An independent deep copy (refined levels included)."""
        handle = _capi.linea_surface()
        call("linea_surface_clone", self, byref(handle))
        return Surface(handle)

    def write(self, path, level=0):
        """Writes a level to .obj (creases kept), .ply, .off or .stl, chosen by extension."""
        call("linea_surface_write_file", self, _path(path), level)

    @property
    def scheme(self):
        """The subdivision Scheme (file tags applied)."""
        return Scheme(self._read_options().scheme)

    @property
    def boundary(self):
        """The Boundary interpolation rule (file tags applied)."""
        return Boundary(self._read_options().boundary)

    def _read_options(self):
        options = _options(None, None)
        call("linea_surface_get_options", self, byref(options))
        return options

    def info(self):
        """The topological summary of the control mesh (a SurfaceInfo)."""
        info = _records.sized(_capi.linea_surface_info)
        call("linea_surface_get_info", self, byref(info))
        return _records.from_struct(_records.SurfaceInfo, info)

    # Creases
    def set_edge_sharpness(self, v0, v1, sharpness):
        """Sets the sharpness of the edge (v0, v1), 0 to remove the crease."""
        call("linea_surface_set_edge_sharpness", self, v0, v1, sharpness)

    def edge_sharpness(self, v0, v1):
        """The sharpness of the edge (v0, v1)."""
        value = c_double()
        call("linea_surface_get_edge_sharpness", self, v0, v1, byref(value))
        return value.value

    def set_vertex_sharpness(self, vertex, sharpness):
        """Sets the corner sharpness of a vertex, 0 to remove it."""
        call("linea_surface_set_vertex_sharpness", self, vertex, sharpness)

    def vertex_sharpness(self, vertex):
        """The corner sharpness of a vertex."""
        value = c_double()
        call("linea_surface_get_vertex_sharpness", self, vertex, byref(value))
        return value.value

    def creases(self, level=0):
        """The creased edges of a level: (edges n by 2, sharpness n)."""
        count = c_size_t()
        call("linea_surface_level_crease_count", self, level, byref(count))
        n = count.value
        edges, sharpness = _arrays.out_int32s(n, 2), _arrays.out_doubles(n)
        call("linea_surface_level_creases", self, level, edges, sharpness, n)
        return _arrays.result(edges, n, 2), _arrays.result(sharpness, n)

    # Refinement
    def refine(self, level):
        """Refines uniformly to `level` (0..10); levels 1..level then exist."""
        call("linea_surface_refine", self, level)

    def level_counts(self, level=0):
        """Vertex, face and face-vertex counts of a level (a LevelCounts)."""
        counts = [c_size_t(), c_size_t(), c_size_t()]
        call("linea_surface_level_counts", self, level, *(byref(c) for c in counts))
        return LevelCounts(*(c.value for c in counts))

    def positions(self, level=0):
        """The vertex positions of a level, n by 3."""
        n = self.level_counts(level).vertex_count
        buffer = _arrays.out_doubles(n, 3)
        call("linea_surface_level_positions", self, level, buffer, n)
        return _arrays.result(buffer, n, 3)

    def face_arrays(self, level=0):
        """The faces of a level as (face_sizes, face_vertices), flat."""
        counts = self.level_counts(level)
        sizes = _arrays.out_int32s(counts.face_count)
        vertices = _arrays.out_int32s(counts.face_vertex_count)
        call("linea_surface_level_faces", self, level, sizes, counts.face_count, vertices,
             counts.face_vertex_count)
        return (_arrays.result(sizes, counts.face_count),
                _arrays.result(vertices, counts.face_vertex_count))

    def level_path(self, level, path, closed=False):
        """The vertex path of `level` along the edges of a control-mesh vertex path
        (the directrix of an insertion at that level)."""
        control, n = _arrays.int32s(path, "path")
        count = c_size_t()
        call("linea_surface_level_path", self, level, control, n, int(bool(closed)), None, 0,
             byref(count))
        buffer = _arrays.out_int32s(count.value)
        call("linea_surface_level_path", self, level, control, n, int(bool(closed)), buffer,
             count.value, byref(count))
        return _arrays.result(buffer, count.value)

    def faces(self, level=0):
        """The faces of a level as a list of vertex loops (lists of ints)."""
        sizes, vertices = self.face_arrays(level)
        vertices = [int(v) for v in vertices]
        loops, start = [], 0
        for size in sizes:
            loops.append(vertices[start:start + int(size)])
            start += int(size)
        return loops

    # Limit surface
    def limit_evaluate(self, face, u, v):
        """The limit point at (u, v) of a control face: position, du, dv and unit normal."""
        out = [(c_double * 3)() for _ in range(4)]
        call("linea_surface_limit_evaluate", self, face, u, v, *out)
        return LimitPoint(*(_arrays.vector(b) for b in out))

    def limit_points(self, level=0):
        """Limit positions and unit normals of every vertex of a level: (n by 3, n by 3)."""
        n = self.level_counts(level).vertex_count
        positions, normals = _arrays.out_doubles(n, 3), _arrays.out_doubles(n, 3)
        call("linea_surface_limit_points", self, level, positions, normals, n)
        return _arrays.result(positions, n, 3), _arrays.result(normals, n, 3)

    # Analysis and pictures
    def curvature(self, level=0):
        """Gaussian and mean curvature of the limit surface at every vertex of a level."""
        n = self.level_counts(level).vertex_count
        gaussian, mean = _arrays.out_doubles(n), _arrays.out_doubles(n)
        call("linea_surface_limit_curvature", self, level, gaussian, mean, n)
        return _arrays.result(gaussian, n), _arrays.result(mean, n)

    def principal_curvatures(self, level=0):
        """Principal curvatures k1 >= k2 of the limit surface at every vertex of a level and
        their unit directions (a Principal of n, n, n by 3, n by 3)."""
        n = self.level_counts(level).vertex_count
        k1, k2 = _arrays.out_doubles(n), _arrays.out_doubles(n)
        d1, d2 = _arrays.out_doubles(n, 3), _arrays.out_doubles(n, 3)
        call("linea_surface_limit_principal", self, level, k1, k2, d1, d2, n)
        return _fields.Principal(_arrays.result(k1, n), _arrays.result(k2, n),
                                 _arrays.result(d1, n, 3), _arrays.result(d2, n, 3))

    def field_values(self, field, level=0, **options):
        """The values of a Field at every vertex of a level. Keyword options are the fields
        of linea_field_options (light_point, light_direction, eye, reference: a Surface,
        reference_level)."""
        struct = _fields.field_options(field, options)
        n = self.level_counts(level).vertex_count
        values = _arrays.out_doubles(n)
        call("linea_surface_field_values", self, level, byref(struct), values, n)
        return _arrays.result(values, n)

    def field_statistics(self, field, level=0, vertices=None, **options):
        """The FieldStatistics (count, min, max, mean, rms) of a Field over the vertices of
        a level, or over the given vertex indices; options as field_values()."""
        struct = _fields.field_options(field, options)
        indices, count = _arrays.int32s(vertices, "vertices", allow_none=True)
        return _fields.statistics("linea_surface_field_statistics", self, level, byref(struct),
                                  indices, count)

    def deviation(self, reference, level=0, reference_level=-1):
        """The distance of the limit point of every vertex of a level to the Surface
        `reference` (its level reference_level, -1 for its highest)."""
        if not isinstance(reference, Surface):
            raise invalid_argument("reference", "must be a Surface")
        n = self.level_counts(level).vertex_count
        distances = _arrays.out_doubles(n)
        call("linea_surface_deviation", self, level, reference, reference_level, distances, n)
        return _arrays.result(distances, n)

    def light_lines(self, field, value, level=0, **options):
        """The level set field = value over the faces of a level as a list of LightLine
        (points m by 3, closed); isophotes at angle t to light_direction are value cos t,
        reflection and highlight lines and silhouettes value 0. Options as field_values()."""
        struct = _fields.field_options(field, options)
        return _fields.light_lines("linea_surface_light_lines", self, level, byref(struct),
                                   float(value))

    def render_png(self, path, **options):
        """Renders the surface headless into a PNG file. Keyword options are the fields
        of linea_render_options (width, height, level, field, range, stripes,
        light_direction, light_point, wireframe, auto_frame, camera_position,
        camera_target, camera_up, field_of_view, reference: a Surface for
        Field.DEVIATION, reference_level, lines); the rest keep Linea's defaults."""
        struct = _fields.render_options(options)
        call("linea_surface_render_png", self, byref(struct), _path(path))

    # Sweep-like features (see sweep.py)
    def check_sweep(self, feature):
        """Checks a Sweep against the surface without changing it: a Diagnostics list
        (empty when the feature is valid)."""
        return _sweep.check(self, feature)

    def insert_sweep(self, feature):
        """Inserts a Sweep into the control mesh; returns its Edit. A refused feature
        raises InvalidArgumentError carrying every failure in `.diagnostics`."""
        return _sweep.insert(self, feature)

    def insert_pattern(self, feature, directrices, closed=None):
        """Inserts one Sweep at several directrices (lists of vertex indices), all or
        none; returns one Edit per member."""
        return _sweep.insert_pattern(self, feature, directrices, closed)

    def insert_generated_pattern(self, feature, count, transform):
        """Inserts `count` copies of a Sweep, each moved by a Translation or Rotation from
        the one before; returns one Edit per member."""
        return _sweep.insert_generated_pattern(self, feature, count, transform)

    def apply_character_line(self, line):
        """Deforms the surface to carry a CharacterLine on its limit surface (Catmull-Clark
        only), recorded in the history as one entry; returns its CharlineReport."""
        return _model.apply_character_line(self, line)

    # The feature model (see model.py)
    @property
    def history(self):
        """The History of features, control-point moves and creases, oldest first."""
        return _model.History(self)

    def move_vertex(self, vertex, position):
        """Moves a control vertex to `position`, recorded in the history."""
        _model.move_vertex(self, vertex, position)

    def undo(self):
        """Undoes the last history change; OutOfRangeError when there is none."""
        call("linea_surface_undo", self)

    def redo(self):
        """Redoes the last undone change; OutOfRangeError when there is none."""
        call("linea_surface_redo", self)

    @property
    def undo_count(self):
        """How many changes can be undone and redone (an UndoCounts)."""
        return _model.undo_count(self)

    def save_model(self, path):
        """Writes the model file: the base mesh and the history as JSON (not the undo)."""
        call("linea_surface_save_model", self, _path(path))
