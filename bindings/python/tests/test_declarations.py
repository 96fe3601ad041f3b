"""The binding cannot fall behind the header: every LINEA_API function, struct field and
enum constant of include/linea/linea.h is declared in linea/_capi.py and linea/enums.py."""
import ctypes
import re

import pytest

import linea
from linea import _capi, enums

from conftest import HEADER

# The C types of the header, as the ctypes types _capi declares for them.
SCALARS = {
    "double": ctypes.c_double, "int32_t": ctypes.c_int32, "size_t": ctypes.c_size_t,
    "int": ctypes.c_int, "void": None, "const char*": ctypes.c_char_p,
}


def header_text():
    with open(HEADER, encoding="utf-8") as f:
        text = f.read()
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)  # comments
    return re.sub(r"//[^\n]*", " ", text)


def header_functions():
    """name -> (result type text, [parameter type texts]) of every LINEA_API declaration."""
    functions = {}
    for match in re.finditer(r"LINEA_API\s+([^;]*?)\b(linea_\w+)\s*\(([^;]*?)\)\s*;",
                             header_text(), flags=re.S):
        result, name, parameters = match.groups()
        params = [] if parameters.strip() in ("", "void") else \
            [" ".join(p.split()) for p in parameters.split(",")]
        functions[name] = (" ".join(result.split()), params)
    return functions


def header_enums():
    return {"linea_" + m.group(2): m.group(1)
            for m in re.finditer(r"typedef enum linea_\w+ \{(.*?)\} linea_(\w+);", header_text(),
                                 flags=re.S)}


def header_structs():
    """name -> [(type text, field name, array length or None)] of every struct typedef."""
    structs = {}
    for m in re.finditer(r"typedef struct (linea_\w+) \{(.*?)\} \1;", header_text(), flags=re.S):
        fields = []
        for decl in m.group(2).split(";"):
            decl = " ".join(decl.split())
            if not decl:
                continue
            f = re.match(r"(.*?)\s*\b(\w+)(?:\[(\d+)\])?$", decl)
            fields.append((f.group(1), f.group(2), int(f.group(3)) if f.group(3) else None))
        structs[m.group(1)] = fields
    return structs


def expected_ctype(text, enum_names):
    """The ctypes type a header type text must be declared as, or a checking predicate."""
    text = text.replace("const ", "").strip()
    if text == "char*":
        return ctypes.c_char_p
    if text.endswith("*"):
        pointee = text[:-1].strip()
        if pointee == "char*":
            return ctypes.POINTER(ctypes.c_char_p)
        return ctypes.POINTER(expected_ctype(pointee, enum_names))
    if text in enum_names:
        return ctypes.c_int
    if text in SCALARS:
        return SCALARS[text]
    if text in _capi.STRUCTS:
        return _capi.STRUCTS[text]
    handle = getattr(_capi, text, None)
    assert handle is not None, "%s is not declared in linea/_capi.py" % text
    return handle


def parameter_type(parameter):
    """The type part of "const double* positions" ("const double*")."""
    return re.match(r"(.*?[\s*])\w+$", parameter).group(1).strip()


def test_the_header_is_found_and_parsed():
    functions = header_functions()
    assert "linea_surface_create" in functions
    assert len(functions) >= 50
    assert functions["linea_surface_refine"] == ("linea_status",
                                                 ["linea_surface surface", "int32_t level"])


def test_every_header_function_is_declared():
    missing = sorted(set(header_functions()) - set(_capi.FUNCTIONS))
    assert not missing, "linea.h functions not declared in linea/_capi.py: " + ", ".join(missing)
    unknown = sorted(set(_capi.FUNCTIONS) - set(header_functions()))
    assert not unknown, "linea/_capi.py declares functions linea.h does not have: " + \
        ", ".join(unknown)


@pytest.mark.parametrize("name", sorted(header_functions()))
def test_declaration_matches_the_header(name):
    enum_names = set(header_enums())
    result_text, parameters = header_functions()[name]
    if name not in _capi.FUNCTIONS:
        pytest.fail("%s of linea.h is not declared in linea/_capi.py" % name)
    restype, argtypes = _capi.FUNCTIONS[name]
    assert restype is expected_ctype(result_text, enum_names), name + ": result type"
    assert len(argtypes) == len(parameters), "%s: %d parameters in linea.h, %d declared" % (
        name, len(parameters), len(argtypes))
    for index, (declared, parameter) in enumerate(zip(argtypes, parameters)):
        assert declared is expected_ctype(parameter_type(parameter), enum_names), \
            "%s: parameter %d (%s)" % (name, index, parameter)
    # The loaded library exports it.
    assert hasattr(_capi.lib, name)


def test_every_header_struct_is_declared_field_by_field():
    enum_names = set(header_enums())
    structs = header_structs()
    assert sorted(structs) == sorted(_capi.STRUCTS), "structs of linea.h vs linea/_capi.py"
    for name, fields in structs.items():
        declared = _capi.STRUCTS[name]._fields_
        assert [f[1] for f in fields] == [d[0] for d in declared], name + ": field names"
        for (text, field, length), (_, ctype) in zip(fields, declared):
            expected = expected_ctype(text, enum_names)
            if length is not None:
                assert issubclass(ctype, ctypes.Array) and ctype._length_ == length \
                    and ctype._type_ is expected, "%s.%s" % (name, field)
            else:
                assert ctype is expected, "%s.%s" % (name, field)


def test_every_enum_constant_has_its_value():
    text = header_text()
    constants = dict((n, int(v)) for n, v in re.findall(r"\b(LINEA_[A-Z_]+)\s*=\s*(\d+)", text))
    covered = set()
    for enum_class, prefix in enums.C_PREFIXES.items():
        for member in enum_class:
            c_name = prefix + member.name
            assert constants.get(c_name) == member.value, "%s.%s is not %s" % (
                enum_class.__name__, member.name, c_name)
            covered.add(c_name)
    assert sorted(set(constants) - covered) == [], "enum constants of linea.h without a Python enum"


def test_status_names_come_from_the_library():
    for status in linea.Status:
        assert linea.status_name(status) == "LINEA_" + status.name
