"""BSpline: a B-spline surface handle, its evaluation and analysis, and character lines."""
import collections
import ctypes
import os
from ctypes import byref, c_double, c_int32

from . import _arrays, _capi, _records
from . import bspline_model as _model
from . import fields as _fields
from ._handle import Handle
from .enums import CharlineLaw, CharlineTangency
from .errors import call, enum_argument, invalid_argument

BSplineCounts = collections.namedtuple("BSplineCounts", "degree_u degree_v count_u count_v")
BSplinePoint = collections.namedtuple("BSplinePoint", "position du dv normal gaussian mean")


class CharacterLine:
    """A character line: the `target` polyline the surface must carry, the closed
    `limiting` polyline (last point repeats the first) around the area allowed to move,
    and optionally the `initial` surface line moved onto the target.

    `targets` are more target lines met together with the first, each a polyline or a
    CharacterLine.Target(points, initial=None). `sliding=True` lets each target point
    land anywhere near its starting surface point (usually a smaller change);
    `accuracy` (target_accuracy) sets the point count of each target from a chord
    accuracy relative to the control net's diagonal instead of target_points; `twist`
    is (twist_start, twist_end), the tangent-plane turn in degrees at each target's
    ends (with tangency TARGET or BOTH). Other keywords are fields of
    linea_charline_params; what is not given keeps Linea's default."""

    _FIELDS = ("law", "target_points", "limiting_points", "tangency", "relaxation",
               "adaptive_epsilon", "max_steps", "knots_auto", "sliding", "target_accuracy",
               "twist_start", "twist_end")

    class Target:
        """One more target line: its open polyline and optionally the initial surface
        line moved onto it (None: the target is projected onto the surface)."""

        def __init__(self, points, initial=None):
            self.points, self.initial = points, initial

    def __init__(self, target, limiting, initial=None, targets=(), accuracy=None, twist=None,
                 **fields):
        unknown = set(fields) - set(self._FIELDS)
        if unknown:
            raise invalid_argument(sorted(unknown)[0], "is not a character-line parameter")
        if accuracy is not None:
            fields["target_accuracy"] = accuracy
        if twist is not None:
            try:
                fields["twist_start"], fields["twist_end"] = twist
            except (TypeError, ValueError):
                raise invalid_argument("twist", "must be a pair of angles in degrees "
                                                "(start, end)") from None
        self.target, self.limiting, self.initial, self.fields = target, limiting, initial, fields
        self.targets = [t if isinstance(t, CharacterLine.Target) else CharacterLine.Target(t)
                        for t in (targets or ())]

    @property
    def line_count(self):
        """Lines the report covers: the target lines, then the limiting line."""
        return 1 + len(self.targets) + 1

    def to_c(self):
        """The linea_charline_params and the C arrays it borrows."""
        # Room for the whole struct of the library's header, which may have members
        # this binding does not declare: linea_charline_params_init() fills them all.
        room = ctypes.create_string_buffer(ctypes.sizeof(_capi.linea_charline_params) + 256)
        params = _capi.linea_charline_params.from_buffer(room)
        call("linea_charline_params_init", byref(params))
        params.struct_size = ctypes.sizeof(_capi.linea_charline_params)
        target, params.target_count = _arrays.doubles(self.target, 3, "target")
        limiting, params.limiting_count = _arrays.doubles(self.limiting, 3, "limiting")
        initial, params.initial_count = _arrays.doubles(self.initial, 3, "initial",
                                                        allow_none=True)
        params.target = _arrays.pointer(target, c_double)
        params.limiting = _arrays.pointer(limiting, c_double)
        params.initial = _arrays.pointer(initial, c_double)
        keep = [room, target, limiting, initial]
        if self.targets:
            extra = (_capi.linea_charline_target * len(self.targets))()
            for k, line in enumerate(self.targets):
                name = "targets[%d]" % k
                points, extra[k].count = _arrays.doubles(line.points, 3, name)
                start, extra[k].initial_count = _arrays.doubles(line.initial, 3,
                                                                name + ".initial",
                                                                allow_none=True)
                extra[k].points = _arrays.pointer(points, c_double)
                extra[k].initial = _arrays.pointer(start, c_double)
                keep += [points, start]
            params.extra_targets = extra
            params.extra_target_count = len(self.targets)
            keep.append(extra)
        for name, value in self.fields.items():
            if name == "law":
                value = int(enum_argument(CharlineLaw, value, name))
            elif name == "tangency":
                value = int(enum_argument(CharlineTangency, value, name))
            elif name in ("knots_auto", "sliding"):
                value = int(bool(value))
            elif name in ("target_accuracy", "twist_start", "twist_end", "relaxation",
                          "adaptive_epsilon"):
                value = _number(value, name)
            setattr(params, name, value)
        return params, keep


class BSpline(Handle):
    """A tensor-product (optionally rational) B-spline surface with clamped knots.
    Control point (i, j), i along u, is row i * count_v + j of control_points()."""

    _release = _capi.linea_bspline_release

    @classmethod
    def create(cls, degree_u, degree_v, count_u, count_v, control_points, knots_u=None,
               knots_v=None, weights=None):
        """A surface from its control net (count_u * count_v points, flat or nested);
        knots None for clamped uniform knots on [0, 1]; weights None for polynomial."""
        points, _ = _arrays.doubles(control_points, 3, "control_points")
        ku, nku = _arrays.doubles(knots_u, 1, "knots_u", allow_none=True)
        kv, nkv = _arrays.doubles(knots_v, 1, "knots_v", allow_none=True)
        w, _ = _arrays.doubles(weights, 1, "weights", allow_none=True)
        handle = _capi.linea_bspline()
        call("linea_bspline_create", degree_u, degree_v, count_u, count_v, ku, nku, kv, nkv,
             points, w, byref(handle))
        return cls(handle)

    @classmethod
    def from_file(cls, path):
        """A surface from a file in Linea's text format (docs/bspline-format.md)."""
        handle = _capi.linea_bspline()
        call("linea_bspline_create_from_file", os.fsencode(path), byref(handle))
        return cls(handle)

    def write(self, path, samples=32):
        """Writes .bspline, .igs/.iges, or a samples x samples tessellation (.obj, ...)."""
        call("linea_bspline_write_file", self, os.fsencode(path), samples)

    def clone(self):
        """An independent deep copy."""
        handle = _capi.linea_bspline()
        call("linea_bspline_clone", self, byref(handle))
        return BSpline(handle)

    @property
    def counts(self):
        """Degrees and control net size (a BSplineCounts)."""
        values = [c_int32() for _ in range(4)]
        call("linea_bspline_get_counts", self, *(byref(v) for v in values))
        return BSplineCounts(*(v.value for v in values))

    def control_points(self):
        """The control points, count_u * count_v by 3."""
        c = self.counts
        n = c.count_u * c.count_v
        buffer = _arrays.out_doubles(n, 3)
        call("linea_bspline_control_points", self, buffer, n)
        return _arrays.result(buffer, n, 3)

    def evaluate(self, u, v):
        """Position, first derivatives, unit normal, Gaussian and mean curvature at (u, v)."""
        vectors = [(c_double * 3)() for _ in range(4)]
        gaussian, mean = c_double(), c_double()
        call("linea_bspline_evaluate", self, u, v, *vectors, byref(gaussian), byref(mean))
        return BSplinePoint(*(_arrays.vector(b) for b in vectors), gaussian.value, mean.value)

    def apply_character_line(self, line):
        """Deforms the surface to carry a CharacterLine; returns its CharlineReport."""
        if not isinstance(line, CharacterLine):
            raise invalid_argument("line", "must be a CharacterLine")
        params, keep = line.to_c()
        report = _records.sized(_capi.linea_charline_report)  # zeroed
        lines = (_capi.linea_charline_line_report * line.line_count)()
        report.lines, report.line_capacity = lines, line.line_count
        call("linea_bspline_apply_character_line", self, byref(params), byref(report))
        return _records.charline_report(report)

    # The feature model (see bspline_model.py)
    @classmethod
    def from_model(cls, path):
        """A B-spline surface from a model file (base surface and history,
        docs/feature-model.md), regenerated."""
        handle = _capi.linea_bspline()
        call("linea_bspline_create_from_model", os.fsencode(path), byref(handle))
        return cls(handle)

    @property
    def history(self):
        """The BSplineHistory of character lines and control-point moves, oldest first."""
        return _model.BSplineHistory(self)

    def move_control_point(self, i, j, position):
        """Moves control point (i, j) to `position`, recorded in the history."""
        _model.move_control_point(self, i, j, position)

    def undo(self):
        """Undoes the last history change; OutOfRangeError when there is none."""
        call("linea_bspline_undo", self)

    def redo(self):
        """Redoes the last undone change; OutOfRangeError when there is none."""
        call("linea_bspline_redo", self)

    @property
    def undo_count(self):
        """How many changes can be undone and redone (an UndoCounts)."""
        return _model.undo_count(self)

    def save_model(self, path):
        """Writes the model file: the base surface and the history as JSON (not the undo)."""
        call("linea_bspline_save_model", self, os.fsencode(path))

    # Analysis and pictures: exact, from the derivatives. Grids of samples are uniform
    # over the parameter domain, ends included.
    def curvature(self, u, v):
        """Principal curvatures k1 >= k2 at (u, v) and their unit tangents (a Principal)."""
        k1, k2 = c_double(), c_double()
        d1, d2 = (c_double * 3)(), (c_double * 3)()
        call("linea_bspline_curvature", self, u, v, byref(k1), byref(k2), d1, d2)
        return _fields.Principal(k1.value, k2.value, _arrays.vector(d1), _arrays.vector(d2))

    def field_values(self, field, samples_u, samples_v, **options):
        """The values of a Field on a samples_u by samples_v grid of (u, v): sample (a, b),
        a along u, is row a, column b. Keyword options as Surface.field_values() (without
        reference: Field.DEVIATION is for subdivision surfaces)."""
        struct = _fields.field_options(field, options)
        n = samples_u * samples_v if samples_u > 0 and samples_v > 0 else 0
        values = _arrays.out_doubles(n)
        call("linea_bspline_field_values", self, byref(struct), samples_u, samples_v, values, n)
        return _arrays.result(values, samples_u, samples_v)

    def light_lines(self, field, value, samples=64, **options):
        """The level set field = value over a samples by samples grid as a list of
        LightLine (points m by 3, closed), as Surface.light_lines()."""
        struct = _fields.field_options(field, options)
        return _fields.light_lines("linea_bspline_light_lines", self, byref(struct), samples,
                                   float(value))

    def field_statistics(self, field, u_range, v_range, samples=32, **options):
        """The FieldStatistics of a Field over [u0, u1] x [v0, v1] (u_range, v_range),
        sampled on a samples by samples grid of the rectangle."""
        struct = _fields.field_options(field, options)
        (u0, u1), (v0, v1) = _range(u_range, "u_range"), _range(v_range, "v_range")
        return _fields.statistics("linea_bspline_field_statistics", self, byref(struct),
                                  u0, u1, v0, v1, samples)

    def render_png(self, path, samples=64, **options):
        """Renders the surface headless into a PNG file, drawn on a samples by samples grid;
        keyword options as Surface.render_png() (level is ignored, wireframe draws the
        control net)."""
        struct = _fields.render_options(options)
        call("linea_bspline_render_png", self, byref(struct), samples, os.fsencode(path))


def _number(value, parameter):
    """A float parameter, or InvalidArgumentError naming it."""
    try:
        return float(value)
    except (TypeError, ValueError):
        raise invalid_argument(parameter, "must be a number") from None


def _range(value, parameter):
    """(low, high) of a parameter range given as a pair of numbers."""
    try:
        low, high = value
        return float(low), float(high)
    except (TypeError, ValueError):
        raise invalid_argument(parameter, "must be a pair of numbers (low, high)") from None
