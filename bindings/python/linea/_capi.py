"""ctypes declarations of include/linea/linea.h, written by hand in the header's order.

tests/test_declarations.py parses the header and checks that every LINEA_API
function and every struct field is declared here, with matching types.
"""
from ctypes import POINTER, Structure, c_char_p, c_double, c_int, c_int32, c_size_t

from . import _loader

lib, library_path = _loader.load()

# C enums are passed as int.
linea_status = c_int
linea_scheme = c_int
linea_boundary = c_int
linea_feature_class = c_int
linea_behaviour = c_int
linea_section_kind = c_int
linea_portion_law = c_int
linea_pattern_kind = c_int
linea_field = c_int
linea_charline_law = c_int
linea_charline_tangency = c_int
linea_history_kind = c_int
linea_entry_state = c_int


class _Opaque(Structure):
    """The pointee of a handle type: never looked into."""


class linea_surface_t(_Opaque):
    pass


class linea_diagnostics_t(_Opaque):
    pass


class linea_edit_t(_Opaque):
    pass


class linea_bspline_t(_Opaque):
    pass


linea_surface = POINTER(linea_surface_t)
linea_diagnostics = POINTER(linea_diagnostics_t)
linea_edit = POINTER(linea_edit_t)
linea_bspline = POINTER(linea_bspline_t)

c_double_p = POINTER(c_double)
c_int32_p = POINTER(c_int32)
c_size_t_p = POINTER(c_size_t)


# ---------------------------------------------------------------- Surfaces
class linea_surface_options(Structure):
    _fields_ = [
        ("struct_size", c_size_t),
        ("scheme", linea_scheme),
        ("boundary", linea_boundary),
    ]


class linea_surface_info(Structure):
    _fields_ = [
        ("struct_size", c_size_t),
        ("vertex_count", c_size_t),
        ("face_count", c_size_t),
        ("edge_count", c_size_t),
        ("boundary_edge_count", c_size_t),
        ("boundary_loop_count", c_size_t),
        ("component_count", c_size_t),
        ("euler_characteristic", c_int32),
        ("genus", c_int32),
        ("crease_edge_count", c_size_t),
        ("corner_vertex_count", c_size_t),
        ("extraordinary_vertex_count", c_size_t),
        ("non_quad_face_count", c_size_t),
        ("refined_level", c_int32),
    ]


# ---------------------------------------------------------------- Sweep-like features
class linea_portion(Structure):
    _fields_ = [
        ("start", c_int32),
        ("law", linea_portion_law),
        ("k0", c_double),
        ("k1", c_double),
    ]


class linea_sweep_params(Structure):
    _fields_ = [
        ("struct_size", c_size_t),
        ("feature_class", linea_feature_class),
        ("section_points", c_double_p),
        ("section_point_count", c_size_t),
        ("section_kind", linea_section_kind),
        ("section_closed", c_int32),
        ("directrix", c_int32_p),
        ("directrix_count", c_size_t),
        ("directrix_closed", c_int32),
        ("behaviour", linea_behaviour),
        ("k", c_double),
        ("k0", c_double),
        ("k1", c_double),
        ("portions", POINTER(linea_portion)),
        ("portion_count", c_size_t),
        ("alpha", c_double),
        ("scale_width", c_int32),
        ("scale_height", c_int32),
        ("insertion_level", c_int32),
        ("crease_sharpness", c_double),
        ("directrix_curve", c_double_p),
        ("directrix_curve_count", c_size_t),
        ("snap_tolerance", c_double),
    ]


class linea_edit_summary(Structure):
    _fields_ = [
        ("struct_size", c_size_t),
        ("vertices_before", c_size_t),
        ("vertices_after", c_size_t),
        ("faces_before", c_size_t),
        ("faces_after", c_size_t),
        ("removed_vertex_count", c_size_t),
        ("added_vertex_count", c_size_t),
        ("removed_face_count", c_size_t),
        ("added_face_count", c_size_t),
        ("added_face_vertex_count", c_size_t),
        ("moved_vertex_count", c_size_t),
        ("moved_face_count", c_size_t),
        ("influence_face_count", c_size_t),
        ("insert_ms", c_double),
        ("insertion_level", c_int32),
        ("directrix_embedding", c_int32),
    ]


class linea_pattern_transform(Structure):
    _fields_ = [
        ("struct_size", c_size_t),
        ("kind", linea_pattern_kind),
        ("step", c_double * 3),
        ("axis_point", c_double * 3),
        ("axis_direction", c_double * 3),
        ("angle", c_double),
    ]


# ---------------------------------------------------------------- Analysis and pictures
class linea_render_options(Structure):
    _fields_ = [
        ("struct_size", c_size_t),
        ("width", c_int32),
        ("height", c_int32),
        ("level", c_int32),
        ("field", linea_field),
        ("range", c_double),
        ("stripes", c_int32),
        ("light_direction", c_double * 3),
        ("light_point", c_double * 3),
        ("wireframe", c_int32),
        ("auto_frame", c_int32),
        ("camera_position", c_double * 3),
        ("camera_target", c_double * 3),
        ("camera_up", c_double * 3),
        ("field_of_view", c_double),
        ("reference", linea_surface),
        ("reference_level", c_int32),
        ("lines", c_int32),
    ]


class linea_field_options(Structure):
    _fields_ = [
        ("struct_size", c_size_t),
        ("field", linea_field),
        ("light_point", c_double * 3),
        ("light_direction", c_double * 3),
        ("eye", c_double * 3),
        ("reference", linea_surface),
        ("reference_level", c_int32),
    ]


class linea_field_statistics(Structure):
    _fields_ = [
        ("struct_size", c_size_t),
        ("count", c_size_t),
        ("min", c_double),
        ("max", c_double),
        ("mean", c_double),
        ("rms", c_double),
    ]


# ---------------------------------------------------------------- B-splines and character lines
class linea_charline_target(Structure):
    _fields_ = [
        ("points", c_double_p),
        ("count", c_size_t),
        ("initial", c_double_p),
        ("initial_count", c_size_t),
    ]


class linea_charline_limiting(Structure):
    _fields_ = [
        ("points", c_double_p),
        ("count", c_size_t),
    ]


class linea_charline_params(Structure):
    _fields_ = [
        ("struct_size", c_size_t),
        ("target", c_double_p),
        ("target_count", c_size_t),
        ("initial", c_double_p),
        ("initial_count", c_size_t),
        ("limiting", c_double_p),
        ("limiting_count", c_size_t),
        ("law", linea_charline_law),
        ("target_points", c_int32),
        ("limiting_points", c_int32),
        ("tangency", linea_charline_tangency),
        ("relaxation", c_double),
        ("adaptive_epsilon", c_double),
        ("max_steps", c_int32),
        ("knots_auto", c_int32),
        ("extra_targets", POINTER(linea_charline_target)),
        ("extra_target_count", c_size_t),
        ("sliding", c_int32),
        ("target_accuracy", c_double),
        ("twist_start", c_double),
        ("twist_end", c_double),
        ("extra_limiting", POINTER(linea_charline_limiting)),
        ("extra_limiting_count", c_size_t),
    ]


class linea_charline_line_report(Structure):
    _fields_ = [
        ("relative_deviation", c_double),
        ("position_constraints", c_int32),
        ("tangency_constraints", c_int32),
    ]


class linea_charline_report(Structure):
    _fields_ = [
        ("struct_size", c_size_t),
        ("target_relative_deviation", c_double),
        ("limiting_relative_deviation", c_double),
        ("target_constraints", c_int32),
        ("limiting_constraints", c_int32),
        ("iterations", c_int32),
        ("knots_added", c_int32),
        ("free_nodes", c_int32),
        ("gaussian_min", c_double),
        ("gaussian_max", c_double),
        ("solve_ms", c_double),
        ("stop_reason", c_int32),
        ("line_count", c_int32),
        ("lines", POINTER(linea_charline_line_report)),
        ("line_capacity", c_size_t),
    ]


# ---------------------------------------------------------------- Feature model
class linea_feature_info(Structure):
    _fields_ = [
        ("struct_size", c_size_t),
        ("id", c_int32),
        ("kind", linea_history_kind),
        ("feature_class", linea_feature_class),
        ("state", linea_entry_state),
        ("diagnostic_count", c_size_t),
        ("vertex_count", c_size_t),
        ("added_vertex_count", c_size_t),
        ("removed_vertex_count", c_size_t),
        ("added_face_count", c_size_t),
        ("removed_face_count", c_size_t),
        ("position", c_double * 3),
        ("sharpness", c_double),
    ]


# ---------------------------------------------------------------- Functions
# name: (result type, [argument types]), in the header's order.
FUNCTIONS = {
    # Versions and errors
    "linea_version": (c_char_p, []),
    "linea_version_number": (c_int32, []),
    "linea_last_error_message": (c_char_p, []),
    "linea_status_name": (c_char_p, [linea_status]),
    # Surfaces
    "linea_surface_options_init": (linea_status, [POINTER(linea_surface_options)]),
    "linea_surface_create": (linea_status, [POINTER(linea_surface_options), c_double_p, c_size_t,
                                            c_int32_p, c_size_t, c_int32_p, c_size_t,
                                            POINTER(linea_surface)]),
    "linea_surface_create_from_file": (linea_status, [c_char_p, POINTER(linea_surface_options),
                                                      POINTER(linea_surface)]),
    "linea_surface_clone": (linea_status, [linea_surface, POINTER(linea_surface)]),
    "linea_surface_release": (None, [linea_surface]),
    "linea_surface_write_file": (linea_status, [linea_surface, c_char_p, c_int32]),
    "linea_surface_get_options": (linea_status, [linea_surface, POINTER(linea_surface_options)]),
    "linea_surface_get_info": (linea_status, [linea_surface, POINTER(linea_surface_info)]),
    # Creases
    "linea_surface_set_edge_sharpness": (linea_status, [linea_surface, c_int32, c_int32, c_double]),
    "linea_surface_get_edge_sharpness": (linea_status, [linea_surface, c_int32, c_int32,
                                                        c_double_p]),
    "linea_surface_set_vertex_sharpness": (linea_status, [linea_surface, c_int32, c_double]),
    "linea_surface_get_vertex_sharpness": (linea_status, [linea_surface, c_int32, c_double_p]),
    "linea_surface_level_crease_count": (linea_status, [linea_surface, c_int32, c_size_t_p]),
    "linea_surface_level_creases": (linea_status, [linea_surface, c_int32, c_int32_p, c_double_p,
                                                   c_size_t]),
    # Refinement
    "linea_surface_refine": (linea_status, [linea_surface, c_int32]),
    "linea_surface_level_counts": (linea_status, [linea_surface, c_int32, c_size_t_p, c_size_t_p,
                                                  c_size_t_p]),
    "linea_surface_level_positions": (linea_status, [linea_surface, c_int32, c_double_p,
                                                     c_size_t]),
    "linea_surface_level_faces": (linea_status, [linea_surface, c_int32, c_int32_p, c_size_t,
                                                 c_int32_p, c_size_t]),
    "linea_surface_level_path": (linea_status, [linea_surface, c_int32, c_int32_p, c_size_t,
                                                c_int32, c_int32_p, c_size_t, c_size_t_p]),
    # Limit surface
    "linea_surface_limit_evaluate": (linea_status, [linea_surface, c_int32, c_double, c_double,
                                                    c_double_p, c_double_p, c_double_p,
                                                    c_double_p]),
    "linea_surface_limit_points": (linea_status, [linea_surface, c_int32, c_double_p, c_double_p,
                                                  c_size_t]),
    # Sweep-like features
    "linea_sweep_params_init": (linea_status, [POINTER(linea_sweep_params)]),
    "linea_diagnostics_count": (linea_status, [linea_diagnostics, c_size_t_p]),
    "linea_diagnostics_get": (linea_status, [linea_diagnostics, c_size_t, c_int32_p,
                                             POINTER(c_char_p), POINTER(c_char_p)]),
    "linea_diagnostic_code_name": (c_char_p, [c_int32]),
    "linea_diagnostics_release": (None, [linea_diagnostics]),
    "linea_surface_check_sweep": (linea_status, [linea_surface, POINTER(linea_sweep_params),
                                                 POINTER(linea_diagnostics)]),
    "linea_surface_insert_sweep": (linea_status, [linea_surface, POINTER(linea_sweep_params),
                                                  POINTER(linea_edit), POINTER(linea_diagnostics)]),
    "linea_surface_insert_sweep_pattern": (linea_status, [linea_surface,
                                                          POINTER(linea_sweep_params), c_int32_p,
                                                          c_size_t_p, c_int32_p, c_size_t,
                                                          POINTER(linea_edit),
                                                          POINTER(linea_diagnostics)]),
    "linea_pattern_transform_init": (linea_status, [POINTER(linea_pattern_transform)]),
    "linea_surface_insert_sweep_generated_pattern": (linea_status, [
        linea_surface, POINTER(linea_sweep_params), c_int32, POINTER(linea_pattern_transform),
        POINTER(linea_edit), POINTER(linea_diagnostics)]),
    "linea_edit_get_summary": (linea_status, [linea_edit, POINTER(linea_edit_summary)]),
    "linea_edit_removed": (linea_status, [linea_edit, c_int32_p, c_size_t, c_int32_p, c_size_t]),
    "linea_edit_added_vertices": (linea_status, [linea_edit, c_int32_p, c_double_p, c_size_t]),
    "linea_edit_added_faces": (linea_status, [linea_edit, c_int32_p, c_int32_p, c_size_t,
                                              c_int32_p, c_size_t]),
    "linea_edit_moved": (linea_status, [linea_edit, c_int32_p, c_int32_p, c_size_t, c_int32_p,
                                        c_int32_p, c_size_t]),
    "linea_edit_release": (None, [linea_edit]),
    # Surface analysis and pictures
    "linea_surface_limit_curvature": (linea_status, [linea_surface, c_int32, c_double_p,
                                                     c_double_p, c_size_t]),
    "linea_render_options_init": (linea_status, [POINTER(linea_render_options)]),
    "linea_surface_render_png": (linea_status, [linea_surface, POINTER(linea_render_options),
                                                c_char_p]),
    "linea_surface_limit_principal": (linea_status, [linea_surface, c_int32, c_double_p,
                                                     c_double_p, c_double_p, c_double_p,
                                                     c_size_t]),
    "linea_field_options_init": (linea_status, [POINTER(linea_field_options)]),
    "linea_surface_field_values": (linea_status, [linea_surface, c_int32,
                                                  POINTER(linea_field_options), c_double_p,
                                                  c_size_t]),
    "linea_surface_deviation": (linea_status, [linea_surface, c_int32, linea_surface, c_int32,
                                               c_double_p, c_size_t]),
    "linea_surface_light_lines": (linea_status, [linea_surface, c_int32,
                                                 POINTER(linea_field_options), c_double,
                                                 c_size_t_p, c_size_t_p, c_double_p, c_size_t,
                                                 c_int32_p, c_int32_p, c_size_t]),
    "linea_surface_field_statistics": (linea_status, [linea_surface, c_int32,
                                                      POINTER(linea_field_options), c_int32_p,
                                                      c_size_t, POINTER(linea_field_statistics)]),
    # B-spline surfaces and character lines
    "linea_bspline_create": (linea_status, [c_int32, c_int32, c_int32, c_int32, c_double_p,
                                            c_size_t, c_double_p, c_size_t, c_double_p,
                                            c_double_p, POINTER(linea_bspline)]),
    "linea_bspline_create_from_file": (linea_status, [c_char_p, POINTER(linea_bspline)]),
    "linea_bspline_write_file": (linea_status, [linea_bspline, c_char_p, c_int32]),
    "linea_bspline_clone": (linea_status, [linea_bspline, POINTER(linea_bspline)]),
    "linea_bspline_release": (None, [linea_bspline]),
    "linea_bspline_get_counts": (linea_status, [linea_bspline, c_int32_p, c_int32_p, c_int32_p,
                                                c_int32_p]),
    "linea_bspline_control_points": (linea_status, [linea_bspline, c_double_p, c_size_t]),
    "linea_bspline_evaluate": (linea_status, [linea_bspline, c_double, c_double, c_double_p,
                                              c_double_p, c_double_p, c_double_p, c_double_p,
                                              c_double_p]),
    "linea_charline_params_init": (linea_status, [POINTER(linea_charline_params)]),
    "linea_bspline_apply_character_line": (linea_status, [linea_bspline,
                                                          POINTER(linea_charline_params),
                                                          POINTER(linea_charline_report)]),
    # Character lines on subdivision surfaces
    "linea_surface_apply_character_line": (linea_status, [linea_surface,
                                                          POINTER(linea_charline_params),
                                                          POINTER(linea_charline_report)]),
    # B-spline surface analysis and pictures
    "linea_bspline_curvature": (linea_status, [linea_bspline, c_double, c_double, c_double_p,
                                               c_double_p, c_double_p, c_double_p]),
    "linea_bspline_field_values": (linea_status, [linea_bspline, POINTER(linea_field_options),
                                                  c_int32, c_int32, c_double_p, c_size_t]),
    "linea_bspline_light_lines": (linea_status, [linea_bspline, POINTER(linea_field_options),
                                                 c_int32, c_double, c_size_t_p, c_size_t_p,
                                                 c_double_p, c_size_t, c_int32_p, c_int32_p,
                                                 c_size_t]),
    "linea_bspline_field_statistics": (linea_status, [linea_bspline,
                                                      POINTER(linea_field_options), c_double,
                                                      c_double, c_double, c_double, c_int32,
                                                      POINTER(linea_field_statistics)]),
    "linea_bspline_render_png": (linea_status, [linea_bspline, POINTER(linea_render_options),
                                                c_int32, c_char_p]),
    # Feature model
    "linea_surface_feature_count": (linea_status, [linea_surface, c_size_t_p]),
    "linea_surface_feature_info": (linea_status, [linea_surface, c_size_t,
                                                  POINTER(linea_feature_info)]),
    "linea_surface_feature_vertices": (linea_status, [linea_surface, c_size_t, c_int32_p,
                                                      c_size_t]),
    "linea_surface_feature_params": (linea_status, [linea_surface, c_size_t,
                                                    POINTER(linea_sweep_params)]),
    "linea_surface_feature_diagnostics": (linea_status, [linea_surface, c_size_t,
                                                         POINTER(linea_diagnostics)]),
    "linea_surface_feature_set_params": (linea_status, [linea_surface, c_size_t,
                                                        POINTER(linea_sweep_params),
                                                        POINTER(linea_diagnostics)]),
    "linea_surface_feature_charline_params": (linea_status, [linea_surface, c_size_t,
                                                             POINTER(linea_charline_params)]),
    "linea_surface_feature_set_charline_params": (linea_status, [linea_surface, c_size_t,
                                                                 POINTER(linea_charline_params),
                                                                 POINTER(linea_charline_report),
                                                                 POINTER(linea_diagnostics)]),
    "linea_surface_feature_suppress": (linea_status, [linea_surface, c_size_t, c_int32]),
    "linea_surface_feature_delete": (linea_status, [linea_surface, c_size_t]),
    "linea_surface_feature_move": (linea_status, [linea_surface, c_size_t, c_size_t]),
    "linea_surface_move_vertex": (linea_status, [linea_surface, c_int32, c_double_p]),
    "linea_surface_undo": (linea_status, [linea_surface]),
    "linea_surface_redo": (linea_status, [linea_surface]),
    "linea_surface_undo_count": (linea_status, [linea_surface, c_size_t_p, c_size_t_p]),
    "linea_surface_save_model": (linea_status, [linea_surface, c_char_p]),
    "linea_surface_create_from_model": (linea_status, [c_char_p, POINTER(linea_surface)]),
    # Feature model of B-spline surfaces
    "linea_bspline_feature_count": (linea_status, [linea_bspline, c_size_t_p]),
    "linea_bspline_feature_info": (linea_status, [linea_bspline, c_size_t,
                                                  POINTER(linea_feature_info)]),
    "linea_bspline_feature_control_point": (linea_status, [linea_bspline, c_size_t, c_int32_p,
                                                           c_int32_p]),
    "linea_bspline_feature_params": (linea_status, [linea_bspline, c_size_t,
                                                    POINTER(linea_charline_params)]),
    "linea_bspline_feature_diagnostics": (linea_status, [linea_bspline, c_size_t,
                                                         POINTER(linea_diagnostics)]),
    "linea_bspline_feature_set_params": (linea_status, [linea_bspline, c_size_t,
                                                        POINTER(linea_charline_params),
                                                        POINTER(linea_charline_report),
                                                        POINTER(linea_diagnostics)]),
    "linea_bspline_feature_suppress": (linea_status, [linea_bspline, c_size_t, c_int32]),
    "linea_bspline_feature_delete": (linea_status, [linea_bspline, c_size_t]),
    "linea_bspline_feature_move": (linea_status, [linea_bspline, c_size_t, c_size_t]),
    "linea_bspline_move_control_point": (linea_status, [linea_bspline, c_int32, c_int32,
                                                        c_double_p]),
    "linea_bspline_undo": (linea_status, [linea_bspline]),
    "linea_bspline_redo": (linea_status, [linea_bspline]),
    "linea_bspline_undo_count": (linea_status, [linea_bspline, c_size_t_p, c_size_t_p]),
    "linea_bspline_save_model": (linea_status, [linea_bspline, c_char_p]),
    "linea_bspline_create_from_model": (linea_status, [c_char_p, POINTER(linea_bspline)]),
}

# Every struct of the header, by its C name (checked against the header by the tests).
STRUCTS = {cls.__name__: cls for cls in (
    linea_surface_options, linea_surface_info, linea_portion, linea_sweep_params,
    linea_edit_summary, linea_pattern_transform, linea_render_options, linea_field_options,
    linea_field_statistics, linea_charline_target, linea_charline_limiting, linea_charline_params,
    linea_charline_line_report, linea_charline_report, linea_feature_info)}


def _declare():
    """Sets restype and argtypes of every function; a missing symbol is an ImportError."""
    for name, (restype, argtypes) in FUNCTIONS.items():
        try:
            function = getattr(lib, name)
        except AttributeError:
            raise ImportError("linea: %s has no %s: the library is older than this binding"
                              % (library_path, name)) from None
        function.restype = restype
        function.argtypes = argtypes
        globals()[name] = function


_declare()
