#!/usr/bin/env python3
"""Fails, naming the function, when a LINEA_API function of linea.h is called by none of
tests/capi/test_bad_input_*.cpp (the tests that feed every entry point bad input)."""
import argparse
import glob
import os
import re
import sys


def header_functions(path):
    """The names of the functions declared with LINEA_API, in header order."""
    text = open(path, encoding="utf-8").read()
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)  # block comments
    text = re.sub(r"//[^\n]*", " ", text)  # line comments
    text = re.sub(r"^\s*#(?:[^\n]*\\\n)*[^\n]*", " ", text, flags=re.M)  # preprocessor lines
    names = []
    for decl in re.finditer(r"\bLINEA_API\b([^;{]*)", text):
        call = re.search(r"([A-Za-z_]\w*)\s*\(", decl.group(1))
        if call and call.group(1) not in names:
            names.append(call.group(1))
    return names


def called_functions(sources):
    """Every identifier followed by '(' in the sources, comments and strings removed."""
    called = set()
    for source in sources:
        text = open(source, encoding="utf-8").read()
        text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
        text = re.sub(r"//[^\n]*", " ", text)
        text = re.sub(r'"(?:\\.|[^"\\])*"', '""', text)
        called.update(re.findall(r"\b(linea_\w+)\s*\(", text))
    return called


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--header", required=True)
    parser.add_argument("--tests-dir", required=True, help="tests/capi")
    args = parser.parse_args()
    functions = header_functions(args.header)
    sources = sorted(glob.glob(os.path.join(args.tests_dir, "test_bad_input_*.cpp")))
    if not functions:
        print("no LINEA_API function found in %s" % args.header)
        return 1
    if not sources:
        print("no test_bad_input_*.cpp in %s" % args.tests_dir)
        return 1
    called = called_functions(sources)
    missing = [name for name in functions if name not in called]
    for name in missing:
        print("%s: no bad-input test calls it (add one to a tests/capi/test_bad_input_*.cpp)" % name)
    print("%d of %d LINEA_API functions have bad-input tests (%d files)"
          % (len(functions) - len(missing), len(functions), len(sources)))
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
