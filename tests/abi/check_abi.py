#!/usr/bin/env python3
"""Dumps liblinea's ABI with abidw and compares it with the stored baseline.

  check_abi.py dump    --abidw A --library L --headers-dir D --source-dir S --out F
  check_abi.py compare --abidw A --abidiff B --library L --headers-dir D --source-dir S
                       --header linea.h --baseline linea.abi --suppressions linea.abignore
                       --workdir W

`compare` fails on an incompatible change unless LINEA_VERSION_MAJOR in the header
differs from the baseline's SONAME major. Compatible: new functions, new enumerators,
members appended to a struct whose first member is `struct_size`. Incompatible:
anything else that changes a function's signature, a struct's layout, an enumerator's
value, a public typedef, or removes an exported symbol. Two independent judges:
abidiff (libabigail) with the struct_size growth suppressed, and a layout comparison of
the two ABI XML files done here, which is what allows that growth and nothing else.
"""
import argparse
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

ABIDW_OPTIONS = [
    "--drop-private-types",        # types defined outside include/linea are opaque
    "--exported-interfaces-only",  # only what the linea_* symbols reach
    "--no-show-locs", "--no-corpus-path", "--no-comp-dir-path", "--no-elf-needed",
]


def dump(abidw, library, headers_dir, source_dir, out):
    """Writes the ABI of `library` as abixml, with paths made relative to the sources."""
    result = subprocess.run([abidw, "--headers-dir", headers_dir, *ABIDW_OPTIONS, library],
                            capture_output=True, text=True)
    if result.returncode != 0:
        sys.stderr.write(result.stderr)
        raise SystemExit(f"abidw failed with exit code {result.returncode}")
    text = result.stdout.replace("path='" + source_dir.rstrip("/") + "/", "path='")
    if "<class-decl" not in text and "<enum-decl" not in text:
        raise SystemExit(f"abidw found no types in {library}: was it built with -g "
                         "(cmake/LineaAbi.cmake, LINEA_ABI_DEBUG_INFO=ON)?")
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    with open(out, "w", encoding="utf-8") as f:
        f.write(text)


class Abi:
    """The parts of an abixml corpus that make up the C ABI, with type ids resolved to names."""

    def __init__(self, path):
        self.root = ET.parse(path).getroot()
        self.by_id = {e.get("id"): e for e in self.root.iter() if e.get("id")}
        soname = self.root.get("soname", "")
        match = re.fullmatch(r"liblinea\.so\.(\d+)", soname)
        self.soname = soname
        self.major = int(match.group(1)) if match else None
        self.symbols = {e.get("name") for e in self.root.iter("elf-symbol")}
        self.functions, self.variables = {}, {}
        self.structs, self.enums, self.typedefs = {}, {}, {}
        for e in self.root.iter("function-decl"):
            if e.get("elf-symbol-id"):
                self.functions[e.get("elf-symbol-id")] = self.signature(e)
        for e in self.root.iter("var-decl"):
            if e.get("elf-symbol-id"):
                self.variables[e.get("elf-symbol-id")] = self.name(e.get("type-id"))
        for e in self.root.iter():
            name = e.get("name", "")
            if not name.startswith("linea_"):
                continue
            if e.tag in ("class-decl", "union-decl"):
                if e.get("is-declaration-only") == "yes":
                    self.structs.setdefault(name, None)
                else:
                    members = []
                    for m in e.findall("data-member"):
                        var = m.find("var-decl")
                        members.append((var.get("name"), int(m.get("layout-offset-in-bits", 0)),
                                        self.name(var.get("type-id"))))
                    self.structs[name] = (int(e.get("size-in-bits", 0)), members)
            elif e.tag == "enum-decl":
                values = {x.get("name"): int(x.get("value")) for x in e.findall("enumerator")}
                underlying = e.find("underlying-type")
                size = self.by_id.get(underlying.get("type-id")) if underlying is not None else None
                self.enums[name] = (size.get("size-in-bits") if size is not None else None, values)
            elif e.tag == "typedef-decl":
                self.typedefs[name] = self.name(e.get("type-id"))

    def signature(self, e):
        params = [self.name(p.get("type-id")) if p.get("is-variadic") != "yes" else "..."
                  for p in e.findall("parameter")]
        ret = e.find("return")
        return (self.name(ret.get("type-id")) if ret is not None else "void", tuple(params))

    def name(self, type_id, depth=0):
        e = self.by_id.get(type_id)
        if e is None or depth > 50:
            return f"<{type_id}>"
        tag = e.tag
        if tag in ("type-decl", "typedef-decl"):
            return e.get("name")
        if tag == "class-decl":
            return ("struct " if e.get("is-struct") == "yes" else "class ") + e.get("name", "")
        if tag == "union-decl":
            return "union " + e.get("name", "")
        if tag == "enum-decl":
            return "enum " + e.get("name", "")
        if tag == "qualified-type-def":
            quals = [q for q in ("const", "volatile", "restrict") if e.get(q) == "yes"]
            return self.name(e.get("type-id"), depth + 1) + " " + " ".join(quals)
        if tag == "pointer-type-def":
            return self.name(e.get("type-id"), depth + 1) + "*"
        if tag == "reference-type-def":
            return self.name(e.get("type-id"), depth + 1) + "&"
        if tag == "array-type-def":
            dims = "".join(f"[{s.get('length', '')}]" for s in e.findall("subrange"))
            return self.name(e.get("type-id"), depth + 1) + dims
        if tag == "function-type":
            ret, params = self.signature(e)
            return f"{ret}({', '.join(params)})"
        return f"<{tag}>"


def compare_layouts(old, new):
    """Returns the list of incompatible differences from `old` to `new`."""
    errors = []
    for symbol, signature in sorted(old.functions.items()):
        if symbol not in new.functions:
            errors.append(f"function {symbol} was removed")
        elif new.functions[symbol] != signature:
            errors.append(f"function {symbol} changed from {signature} to {new.functions[symbol]}")
    for symbol, type_name in sorted(old.variables.items()):
        if symbol not in new.variables:
            errors.append(f"variable {symbol} was removed")
        elif new.variables[symbol] != type_name:
            errors.append(f"variable {symbol} changed type from {type_name} to "
                          f"{new.variables[symbol]}")
    for name, layout in sorted(old.structs.items()):
        if layout is None:
            continue  # an opaque handle: its definition is not part of the ABI
        if new.structs.get(name) is None:
            errors.append(f"struct {name} is no longer defined in the ABI")
            continue
        old_size, old_members = layout
        new_size, new_members = new.structs[name]
        if new_members[:len(old_members)] != old_members:
            for i, was in enumerate(old_members):
                now = new_members[i] if i < len(new_members) else None
                if now != was:
                    errors.append(f"struct {name}: member #{i} (name, bit offset, type) was "
                                  f"{was}, is now {now}")
                    break
        elif new_size != old_size or len(new_members) != len(old_members):
            extensible = old_members and old_members[0][0] == "struct_size"
            if new_size < old_size:
                errors.append(f"struct {name} shrank from {old_size} to {new_size} bits")
            elif not extensible:
                errors.append(f"struct {name} grew from {old_size} to {new_size} bits but has no "
                              "struct_size first member")
    for name, (size, values) in sorted(old.enums.items()):
        if name not in new.enums:
            errors.append(f"enum {name} is no longer part of the ABI")
            continue
        new_size, new_values = new.enums[name]
        if new_size != size:
            errors.append(f"enum {name} changed size from {size} to {new_size} bits")
        for enumerator, value in sorted(values.items()):
            if enumerator not in new_values:
                errors.append(f"enumerator {enumerator} of {name} was removed")
            elif new_values[enumerator] != value:
                errors.append(f"enumerator {enumerator} changed from {value} to "
                              f"{new_values[enumerator]}")
    for name, target in sorted(old.typedefs.items()):
        if name in new.typedefs and new.typedefs[name] != target:
            errors.append(f"typedef {name} changed from {target} to {new.typedefs[name]}")
    return errors


def header_major(header):
    text = open(header, encoding="utf-8").read()
    match = re.search(r"^\s*#\s*define\s+LINEA_VERSION_MAJOR\s+(\d+)", text, re.M)
    if not match:
        raise SystemExit(f"LINEA_VERSION_MAJOR not found in {header}")
    return int(match.group(1))


def run_abidiff(abidiff, extra, baseline, fresh):
    result = subprocess.run([abidiff, *extra, baseline, fresh], capture_output=True, text=True)
    return result.returncode, (result.stdout + result.stderr).strip()


def compare(args):
    fresh_path = os.path.join(args.workdir, "linea.abi")
    dump(args.abidw, args.library, args.headers_dir, args.source_dir, fresh_path)
    old, new = Abi(args.baseline), Abi(fresh_path)
    major = header_major(args.header)
    print(f"baseline {args.baseline}: {old.soname}, {len(old.functions)} functions")
    print(f"library  {args.library}: {new.soname}, {len(new.functions)} functions; "
          f"header LINEA_VERSION_MAJOR {major}")

    full_rc, full_report = run_abidiff(args.abidiff, [], args.baseline, fresh_path)
    print(f"\n--- abidiff report (all changes, exit code {full_rc}) ---")
    print(full_report or "(no ABI change)")

    errors = compare_layouts(old, new)
    gate_rc, gate_report = run_abidiff(
        args.abidiff, ["--no-added-syms", "--suppressions", args.suppressions],
        args.baseline, fresh_path)
    if gate_rc & 3:
        errors.append(f"abidiff failed to run (exit code {gate_rc}): {gate_report}")
    elif gate_rc != 0:
        errors.append(f"abidiff reports incompatible changes (exit code {gate_rc}; "
                      f"8 = incompatible, 4 = needs review):\n{gate_report}")

    added = sorted(set(new.functions) - set(old.functions))
    if added:
        print(f"\nnew functions since the baseline (compatible): {', '.join(added)}")
    if errors and old.major is not None and major != old.major:
        print(f"\nLINEA_VERSION_MAJOR is {major}, the baseline's is {old.major}: an ABI break is "
              "allowed. Refresh the baseline with tests/abi/update-baseline.sh.")
        for error in errors:
            print("  allowed: " + error)
        return 0
    if errors:
        print("\nINCOMPATIBLE ABI CHANGES against tests/abi/linea.abi:")
        for error in errors:
            print("  " + error)
        print("Either keep the ABI compatible, or bump LINEA_VERSION_MAJOR (and the project "
              "version's major, which is the SONAME) and run tests/abi/update-baseline.sh. "
              "If this is a reviewed, compatible change that the tools cannot prove, run "
              "tests/abi/update-baseline.sh and commit the new baseline.")
        return 1
    if full_rc != 0 or added:
        print("\nabi.compatible: compatible changes only; refresh the baseline "
              "(tests/abi/update-baseline.sh) when this API is released.")
    print("abi.compatible: OK")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("mode", choices=["dump", "compare"])
    parser.add_argument("--abidw", default="abidw")
    parser.add_argument("--abidiff", default="abidiff")
    parser.add_argument("--library", required=True)
    parser.add_argument("--headers-dir", required=True)
    parser.add_argument("--source-dir", required=True)
    parser.add_argument("--out")
    parser.add_argument("--header")
    parser.add_argument("--baseline")
    parser.add_argument("--suppressions")
    parser.add_argument("--workdir")
    args = parser.parse_args()
    if args.mode == "dump":
        if not args.out:
            parser.error("dump needs --out")
        dump(args.abidw, args.library, args.headers_dir, args.source_dir, args.out)
        print(f"wrote {args.out}")
        return 0
    for needed in ("header", "baseline", "suppressions", "workdir"):
        if not getattr(args, needed):
            parser.error(f"compare needs --{needed}")
    if not os.path.exists(args.baseline):
        print(f"no ABI baseline at {args.baseline}: create it with tests/abi/update-baseline.sh")
        return 1
    return compare(args)


if __name__ == "__main__":
    sys.exit(main())
