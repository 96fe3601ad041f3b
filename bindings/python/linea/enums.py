"""The enumerations of linea.h as Python IntEnums (values identical to the C constants)."""
import enum


class Status(enum.IntEnum):
    """linea_status: 0 is success, anything else a failure that changed nothing."""
    OK = 0
    ERROR_INVALID_ARGUMENT = 1
    ERROR_INVALID_HANDLE = 2
    ERROR_INVALID_MESH = 3
    ERROR_IO = 4
    ERROR_PARSE = 5
    ERROR_UNSUPPORTED = 6
    ERROR_BUFFER_TOO_SMALL = 7
    ERROR_OUT_OF_RANGE = 8
    ERROR_OUT_OF_MEMORY = 9
    ERROR_CANCELLED = 10
    ERROR_INTERNAL = 11


class Scheme(enum.IntEnum):
    """linea_scheme: the subdivision scheme."""
    CATMULL_CLARK = 0
    LOOP = 1
    BILINEAR = 2


class Boundary(enum.IntEnum):
    """linea_boundary: how boundary vertices are interpolated."""
    EDGE_AND_CORNER = 0
    EDGE_ONLY = 1
    NONE = 2


class FeatureClass(enum.IntEnum):
    """linea_feature_class: groove, cavity and pocket go into the surface."""
    RIB = 0
    GROOVE = 1
    BUMP = 2
    CAVITY = 3
    BOSS = 4
    POCKET = 5


class Behaviour(enum.IntEnum):
    """linea_behaviour: how the scale factor varies along the directrix."""
    CONSTANT = 0
    MONOTONE = 1
    MIXED = 2


class SectionKind(enum.IntEnum):
    """linea_section_kind: what the section's points are."""
    POLYLINE = 0
    CUBIC_BSPLINE = 1


class PortionLaw(enum.IntEnum):
    """linea_portion_law: the law of one portion of a mixed behaviour."""
    CONSTANT = 0
    MONOTONE = 1


class PatternKind(enum.IntEnum):
    """linea_pattern_kind: how the members of a generated pattern follow each other."""
    TRANSLATION = 0
    ROTATION = 1


class Field(enum.IntEnum):
    """linea_field: a scalar field drawn by render_png() or computed by field_values()."""
    NONE = 0
    GAUSSIAN = 1
    MEAN = 2
    ISOPHOTE = 3
    REFLECTION = 4
    HIGHLIGHT = 5
    SILHOUETTE = 6
    DEVIATION = 7


class CharlineLaw(enum.IntEnum):
    """linea_charline_law: how constraint points are spread along a line."""
    UNIFORM = 0
    ARC_LENGTH = 1
    CURVATURE = 2


class CharlineTangency(enum.IntEnum):
    """linea_charline_tangency: which lines also impose tangency."""
    NONE = 0
    TARGET = 1
    LIMITING = 2
    BOTH = 3


class CharlineStop(enum.IntEnum):
    """linea_charline_stop: why the adaptive loop of a character line stopped."""
    SUCCESS = 0
    NO_PROGRESS = 1
    MAX_STEPS = 2


class HistoryKind(enum.IntEnum):
    """linea_history_kind: what a history entry of the feature model is."""
    SWEEP = 0
    VERTEX_MOVE = 1
    CREASE = 2
    CHARACTER_LINE = 3


class EntryState(enum.IntEnum):
    """linea_entry_state: a history entry after the last regeneration."""
    ACTIVE = 0
    SUPPRESSED = 1
    FAILED = 2


# C prefix of each enum's constants, for the declaration test.
C_PREFIXES = {
    Status: "LINEA_", Scheme: "LINEA_SCHEME_", Boundary: "LINEA_BOUNDARY_",
    FeatureClass: "LINEA_FEATURE_", Behaviour: "LINEA_BEHAVIOUR_",
    SectionKind: "LINEA_SECTION_", PortionLaw: "LINEA_PORTION_",
    PatternKind: "LINEA_PATTERN_", Field: "LINEA_FIELD_", CharlineLaw: "LINEA_CHARLINE_LAW_",
    CharlineTangency: "LINEA_CHARLINE_TANGENCY_", CharlineStop: "LINEA_CHARLINE_STOP_",
    HistoryKind: "LINEA_HISTORY_", EntryState: "LINEA_ENTRY_",
}
