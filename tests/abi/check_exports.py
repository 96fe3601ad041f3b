#!/usr/bin/env python3
"""Checks liblinea.so's dynamic symbols against the LINEA_API declarations of linea.h.

Every defined dynamic symbol must start with linea_, every LINEA_API function and
variable of the header must be exported, nothing undeclared may be exported, and the
SONAME must be liblinea.so.<LINEA_VERSION_MAJOR> (= the build's ABI major).
"""
import argparse
import re
import subprocess
import sys


def header_declarations(path):
    """Returns (functions, variables, version major) declared with LINEA_API in the header."""
    text = open(path, encoding="utf-8").read()
    major = re.search(r"^\s*#\s*define\s+LINEA_VERSION_MAJOR\s+(\d+)", text, re.M)
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)  # block comments
    text = re.sub(r"//[^\n]*", " ", text)  # line comments
    text = re.sub(r"^\s*#(?:[^\n]*\\\n)*[^\n]*", " ", text, flags=re.M)  # preprocessor lines
    functions, variables = set(), set()
    for decl in re.finditer(r"\bLINEA_API\b([^;{]*)", text):
        body = decl.group(1)
        call = re.search(r"([A-Za-z_]\w*)\s*\(", body)
        if call and not body.strip().startswith("extern"):
            functions.add(call.group(1))
            continue
        name = re.search(r"([A-Za-z_]\w*)\s*(?:\[[^\]]*\]\s*)*$", body.strip())
        if name:
            variables.add(name.group(1))
    return functions, variables, int(major.group(1)) if major else None


def dynamic_symbols(nm, library):
    """Returns {name: nm type letter} of the defined dynamic symbols."""
    out = subprocess.run([nm, "-D", "--defined-only", library], check=True,
                         capture_output=True, text=True).stdout
    symbols = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) >= 2:
            name = parts[-1].split("@")[0]  # drop symbol versions, if any
            symbols[name] = parts[-2]
    return symbols


def soname(readelf, library):
    out = subprocess.run([readelf, "-d", library], check=True, capture_output=True,
                         text=True).stdout
    match = re.search(r"\(SONAME\)\s+Library soname: \[([^\]]+)\]", out)
    return match.group(1) if match else None


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--library", required=True)
    parser.add_argument("--header", required=True)
    parser.add_argument("--abi-major", type=int, required=True)
    parser.add_argument("--nm", default="nm")
    parser.add_argument("--readelf", default="readelf")
    args = parser.parse_args()

    errors = []
    functions, variables, header_major = header_declarations(args.header)
    symbols = dynamic_symbols(args.nm or "nm", args.library)
    if not functions:
        errors.append(f"no LINEA_API function found in {args.header}")

    for name, kind in sorted(symbols.items()):
        if not name.startswith("linea_"):
            errors.append(f"exported symbol {name} ({kind}) does not start with linea_")
        elif kind.upper() not in "TDBRVWGSI":
            errors.append(f"exported symbol {name} has unexpected kind {kind}")
    for name in sorted(functions):
        if name not in symbols:
            errors.append(f"LINEA_API function {name} is declared in linea.h but not exported")
        elif symbols[name].upper() not in "TWI":
            errors.append(f"{name} is declared as a function but exported as {symbols[name]}")
    for name in sorted(variables):
        if name not in symbols:
            errors.append(f"LINEA_API variable {name} is declared in linea.h but not exported")
    for name in sorted(set(symbols) - functions - variables):
        if name.startswith("linea_"):
            errors.append(f"exported symbol {name} is not declared with LINEA_API in linea.h")

    so = soname(args.readelf or "readelf", args.library)
    if header_major is None:
        errors.append("LINEA_VERSION_MAJOR not found in linea.h")
    elif header_major != args.abi_major:
        errors.append(f"LINEA_VERSION_MAJOR {header_major} in linea.h differs from the "
                      f"build's ABI major (SOVERSION) {args.abi_major}")
    expected = f"liblinea.so.{args.abi_major}"
    if so != expected:
        errors.append(f"SONAME is {so!r}, expected {expected!r}")

    print(f"{len(symbols)} dynamic symbols, {len(functions)} LINEA_API functions, "
          f"{len(variables)} LINEA_API variables, SONAME {so}")
    for error in errors:
        print("ERROR: " + error)
    if errors:
        return 1
    print("abi.exported_symbols: OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
