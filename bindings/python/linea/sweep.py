"""Sweep-like features: the Sweep definition, patterns, Diagnostics and the topology Edit."""
import collections
from ctypes import byref, c_char_p, c_int32, c_size_t

from . import _arrays, _capi, _records
from ._handle import Handle
from .enums import Behaviour, FeatureClass, PatternKind, PortionLaw, SectionKind
from .errors import InvalidArgumentError, call, enum_argument, invalid_argument
from .errors import check as check_status

Portion = collections.namedtuple("Portion", "start law k0 k1", defaults=(0.0,))
Portion.__doc__ = """One portion of a mixed behaviour: from position `start` on the directrix
(0 = its first vertex) to the next portion's start, constant k0 or monotone k0 to k1."""

Diagnostic = collections.namedtuple("Diagnostic", "code code_name parameter message")
Diagnostic.__doc__ = "One failed check: a stable code, its name, the parameter, a sentence."


class Sweep:
    """A sweep-like feature (rib, groove, bump, cavity): a section swept along a directrix.

    section: the section's points (n by 3) anywhere in space; directrix: control-mesh
    vertex indices, or directrix_curve: a polyline near the surface snapped onto edges.
    Every other keyword is a field of linea_sweep_params, kept as an attribute of the
    same name (sweep.k = 1.5); what is None keeps Linea's default (linea_sweep_params_init)."""

    _SCALARS = ("k", "k0", "k1", "alpha", "insertion_level", "crease_sharpness",
                "snap_tolerance")
    _FLAGS = ("section_closed", "directrix_closed", "scale_width", "scale_height")

    def __init__(self, feature_class=FeatureClass.RIB, section=None, directrix=None,
                 behaviour=None, section_kind=None, portions=None, directrix_curve=None,
                 **fields):
        unknown = set(fields) - set(self._SCALARS) - set(self._FLAGS)
        if unknown:
            raise invalid_argument(sorted(unknown)[0], "is not a sweep parameter")
        self.feature_class = enum_argument(FeatureClass, feature_class, "feature_class")
        self.section = section
        self.directrix = directrix
        self.behaviour = enum_argument(Behaviour, behaviour, "behaviour") \
            if behaviour is not None else None
        self.section_kind = enum_argument(SectionKind, section_kind, "section_kind") \
            if section_kind is not None else None
        self.portions = portions
        self.directrix_curve = directrix_curve
        # Scalars and flags not given stay None: Linea's defaults then apply.
        for name in self._SCALARS + self._FLAGS:
            setattr(self, name, fields.get(name))

    def __repr__(self):
        given = ", ".join("%s=%r" % (name, getattr(self, name))
                          for name in ("section", "directrix", "behaviour", "section_kind",
                                       "portions", "directrix_curve") + self._SCALARS +
                          self._FLAGS if getattr(self, name) is not None)
        return "Sweep(%s, %s)" % (self.feature_class.name, given)

    @classmethod
    def from_c(cls, params):
        """The Sweep of a filled linea_sweep_params (its arrays are copied)."""
        def points(pointer, count):
            values = pointer[:3 * count] if count else []
            return [list(values[i:i + 3]) for i in range(0, len(values), 3)]
        fields = {name: getattr(params, name) for name in cls._SCALARS}
        fields.update({name: bool(getattr(params, name)) for name in cls._FLAGS})
        return cls(params.feature_class,
                   section=points(params.section_points, params.section_point_count),
                   directrix=list(params.directrix[:params.directrix_count])
                   if params.directrix_count else None,
                   behaviour=params.behaviour, section_kind=params.section_kind,
                   portions=[Portion(p.start, PortionLaw(p.law), p.k0, p.k1)
                             for p in params.portions[:params.portion_count]]
                   if params.portion_count else None,
                   directrix_curve=points(params.directrix_curve, params.directrix_curve_count)
                   if params.directrix_curve_count else None,
                   **fields)

    def to_c(self):
        """The linea_sweep_params of this feature, and the C arrays it borrows (keep both
        alive for the call)."""
        params = _capi.linea_sweep_params()
        call("linea_sweep_params_init", byref(params))
        keep = []
        params.feature_class = int(self.feature_class)
        section, params.section_point_count = _arrays.doubles(self.section, 3, "section_points")
        params.section_points = _arrays.pointer(section, _capi.c_double)
        keep.append(section)
        if self.directrix is not None:
            directrix, params.directrix_count = _arrays.int32s(self.directrix, "directrix")
            params.directrix = _arrays.pointer(directrix, c_int32)
            keep.append(directrix)
        if self.directrix_curve is not None:
            curve, params.directrix_curve_count = _arrays.doubles(self.directrix_curve, 3,
                                                                  "directrix_curve")
            params.directrix_curve = _arrays.pointer(curve, _capi.c_double)
            keep.append(curve)
        if self.behaviour is not None:
            params.behaviour = int(self.behaviour)
        if self.section_kind is not None:
            params.section_kind = int(self.section_kind)
        if self.portions is not None:
            portions = (_capi.linea_portion * max(1, len(self.portions)))()
            for index, portion in enumerate(self.portions):
                portion = Portion(*portion)
                law = enum_argument(PortionLaw, portion.law, "portions[%d].law" % index)
                portions[index] = _capi.linea_portion(int(portion.start), int(law),
                                                      float(portion.k0), float(portion.k1))
            params.portions = _arrays.pointer(portions, _capi.linea_portion)
            params.portion_count = len(self.portions)
            keep.append(portions)
        for name in self._SCALARS + self._FLAGS:
            value = getattr(self, name)
            if value is not None:
                setattr(params, name, int(bool(value)) if name in self._FLAGS else value)
        return params, keep


class Diagnostics(Handle):
    """The list of every failed check of a feature: len(), indexing and iteration give
    Diagnostic records."""

    _release = _capi.linea_diagnostics_release

    def __len__(self):
        count = c_size_t()
        call("linea_diagnostics_count", self, byref(count))
        return count.value

    def __getitem__(self, index):
        if index < 0:
            index += len(self)
        code, parameter, message = c_int32(), c_char_p(), c_char_p()
        call("linea_diagnostics_get", self, index, byref(code), byref(parameter),
             byref(message))
        return Diagnostic(code.value, _capi.linea_diagnostic_code_name(code.value).decode(),
                          parameter.value.decode("utf-8", "replace"),
                          message.value.decode("utf-8", "replace"))

    def __iter__(self):
        return iter([self[i] for i in range(len(self))])

    def __repr__(self):
        return "Diagnostics(%r)" % list(self)


class Edit(Handle):
    """What an insertion changed in the control mesh, for applying it to a host's own
    arrays: summary, removed, added_vertices, added_faces, moved."""

    _release = _capi.linea_edit_release

    @property
    def summary(self):
        """Sizes of the edit and the insertion's report (an EditSummary)."""
        summary = _records.sized(_capi.linea_edit_summary)
        call("linea_edit_get_summary", self, byref(summary))
        return _records.from_struct(_records.EditSummary, summary)

    def removed(self):
        """Removed (vertex indices, face indices), before the edit, ascending."""
        s = self.summary
        vertices = _arrays.out_int32s(s.removed_vertex_count)
        faces = _arrays.out_int32s(s.removed_face_count)
        call("linea_edit_removed", self, vertices, s.removed_vertex_count, faces,
             s.removed_face_count)
        return (_arrays.result(vertices, s.removed_vertex_count),
                _arrays.result(faces, s.removed_face_count))

    def added_vertices(self):
        """Added (vertex indices after the edit, positions n by 3)."""
        n = self.summary.added_vertex_count
        indices, positions = _arrays.out_int32s(n), _arrays.out_doubles(n, 3)
        call("linea_edit_added_vertices", self, indices, positions, n)
        return _arrays.result(indices, n), _arrays.result(positions, n, 3)

    def added_faces(self):
        """Added (face indices after the edit, loops: lists of new vertex indices)."""
        s = self.summary
        indices, sizes = _arrays.out_int32s(s.added_face_count), _arrays.out_int32s(
            s.added_face_count)
        vertices = _arrays.out_int32s(s.added_face_vertex_count)
        call("linea_edit_added_faces", self, indices, sizes, s.added_face_count, vertices,
             s.added_face_vertex_count)
        loops, start = [], 0
        for size in sizes[:s.added_face_count]:
            loops.append(list(vertices[start:start + size]))
            start += size
        return _arrays.result(indices, s.added_face_count), loops

    def moved(self):
        """Kept elements whose index changed: (vertex_from, vertex_to, face_from, face_to)."""
        s = self.summary
        nv, nf = s.moved_vertex_count, s.moved_face_count
        buffers = [_arrays.out_int32s(nv), _arrays.out_int32s(nv), _arrays.out_int32s(nf),
                   _arrays.out_int32s(nf)]
        call("linea_edit_moved", self, buffers[0], buffers[1], nv, buffers[2], buffers[3], nf)
        return tuple(_arrays.result(b, n) for b, n in zip(buffers, (nv, nv, nf, nf)))

    def apply(self, positions, faces):
        """Applies the edit to a host's own control mesh given as lists (positions n by 3,
        faces as vertex loops) and returns the new (positions, faces) lists, by the
        index rules of docs/c-api.md: nothing is rebuilt, only indices move."""
        s = self.summary
        if len(positions) != s.vertices_before or len(faces) != s.faces_before:
            raise invalid_argument("positions", "the mesh has %d vertices and %d faces, the "
                                   "edit was made on %d and %d" % (len(positions), len(faces),
                                                                   s.vertices_before,
                                                                   s.faces_before))
        new_positions = [None] * s.vertices_after
        new_faces = [None] * s.faces_after
        removed_vertices, removed_faces = (set(int(i) for i in r) for r in self.removed())
        vertex_from, vertex_to, face_from, face_to = self.moved()
        vertex_index = {int(a): int(b) for a, b in zip(vertex_from, vertex_to)}
        face_index = {int(a): int(b) for a, b in zip(face_from, face_to)}
        for old, point in enumerate(positions):
            if old not in removed_vertices:
                new_positions[vertex_index.get(old, old)] = [float(x) for x in point]
        for old, loop in enumerate(faces):
            if old not in removed_faces:
                new_faces[face_index.get(old, old)] = [vertex_index.get(int(v), int(v))
                                                       for v in loop]
        for index, point in zip(*self.added_vertices()):
            new_positions[int(index)] = [float(x) for x in point]
        for index, loop in zip(*self.added_faces()):
            new_faces[int(index)] = [int(v) for v in loop]
        return new_positions, new_faces


class Translation:
    """Each copy of a generated pattern moved by `step` from the one before."""

    def __init__(self, step):
        self.step = step

    def to_c(self):
        transform = _new_transform()
        transform.kind = int(PatternKind.TRANSLATION)
        transform.step = _vector3(self.step, "step")
        return transform


class Rotation:
    """Each copy of a generated pattern turned by `angle` radians about an axis."""

    def __init__(self, angle, axis_point=(0.0, 0.0, 0.0), axis_direction=(0.0, 0.0, 1.0)):
        self.angle, self.axis_point, self.axis_direction = angle, axis_point, axis_direction

    def to_c(self):
        transform = _new_transform()
        transform.kind = int(PatternKind.ROTATION)
        transform.angle = self.angle
        transform.axis_point = _vector3(self.axis_point, "axis_point")
        transform.axis_direction = _vector3(self.axis_direction, "axis_direction")
        return transform


def _new_transform():
    transform = _capi.linea_pattern_transform()
    call("linea_pattern_transform_init", byref(transform))
    return transform


def _vector3(values, parameter):
    vector, count = _arrays.doubles(values, 3, parameter)
    if count != 1:
        raise invalid_argument(parameter, "needs 3 coordinates")
    return vector


def _insert(function, surface, *args):
    """Calls an insertion with a diagnostics out-pointer; a refusal raises with every
    failure attached as `.diagnostics`."""
    diagnostics = _capi.linea_diagnostics()
    status = getattr(_capi, function)(surface, *args, byref(diagnostics))
    with Diagnostics(diagnostics) as found:
        try:
            check_status(status, function)
        except InvalidArgumentError as error:
            error.diagnostics = list(found) if diagnostics else []
            raise


def check(surface, feature):
    """Diagnostics of a feature on a surface; nothing changes."""
    params, keep = feature.to_c()
    diagnostics = _capi.linea_diagnostics()
    call("linea_surface_check_sweep", surface, byref(params), byref(diagnostics))
    return Diagnostics(diagnostics)


def insert(surface, feature):
    """Inserts one feature; returns its Edit."""
    params, keep = feature.to_c()
    edit = _capi.linea_edit()
    _insert("linea_surface_insert_sweep", surface, byref(params), byref(edit))
    return Edit(edit)


def _edits(slots):
    return [Edit(slots[i]) for i in range(len(slots))]


def insert_pattern(surface, feature, directrices, closed=None):
    """Inserts a feature at every directrix (all or none); one Edit per member."""
    if directrices is None or len(directrices) == 0:
        raise invalid_argument("directrices", "needs at least one member")
    params, keep = feature.to_c()
    paths, _ = _arrays.int32s(directrices, "directrices")
    counts = (c_size_t * len(directrices))(*[len(d) for d in directrices])
    flags = None
    if closed is not None:
        if len(closed) != len(directrices):
            raise invalid_argument("closed", "has %d flags for %d directrices"
                                   % (len(closed), len(directrices)))
        flags = (c_int32 * len(closed))(*[int(bool(c)) for c in closed])
    slots = (_capi.linea_edit * len(directrices))()
    _insert("linea_surface_insert_sweep_pattern", surface, byref(params), paths, counts, flags,
            len(directrices), slots)
    return _edits(slots)


def insert_generated_pattern(surface, feature, count, transform):
    """Inserts `count` copies of a feature moved by a Translation or Rotation; one Edit
    per member."""
    if transform is None or not hasattr(transform, "to_c"):
        raise invalid_argument("transform", "must be a Translation or a Rotation")
    params, keep = feature.to_c()
    c_transform = transform.to_c()
    slots = (_capi.linea_edit * max(1, int(count)))()
    _insert("linea_surface_insert_sweep_generated_pattern", surface, byref(params), int(count),
            byref(c_transform), slots)
    return _edits(slots)[:int(count)]
