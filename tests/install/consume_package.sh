#!/usr/bin/env bash
# Installs the build tree into a scratch prefix and consumes it the way a user would:
# find_package(Linea) from samples/ (every sample run and its output checked), the Python
# package with sample 07, and pkg-config linea for a plain compiler call.
#
# usage: consume_package.sh <build-dir> <source-dir> <prefix> <cmake> <c-compiler> <abi-major>
#                           <expect-cli: 0|1> [extra C flags for sanitizer builds...]
# environment: LINEA_PYTHON3 (default /usr/bin/python3) runs sample 07; LINEA_PYTHON_PRELOAD,
# when set, is preloaded into it (the sanitizer runtimes of an instrumented liblinea.so).
set -euo pipefail

build_dir=$1 source_dir=$2 prefix=$3 cmake=$4 cc=$5 abi_major=$6 expect_cli=$7
shift 7
extra_flags=("$@")
samples_build="${prefix}-samples"
pc_build="${prefix}-pkgconfig"

step() { printf '\n== %s\n' "$*"; }
fail() { printf 'install.consume_package: FAILED: %s\n' "$*" >&2; exit 1; }

step "install ${build_dir} into ${prefix}"
rm -rf "${prefix}" "${samples_build}" "${pc_build}"
"${cmake}" --install "${build_dir}" --prefix "${prefix}"

step "installed layout"
libdir=
for candidate in "${prefix}"/lib "${prefix}"/lib64 "${prefix}"/lib/*-linux-gnu; do
  if [[ -e "${candidate}/liblinea.so" ]]; then libdir=${candidate}; break; fi
done
[[ -n "${libdir}" ]] || fail "no liblinea.so under ${prefix}/lib"
[[ -L "${libdir}/liblinea.so" ]] || fail "liblinea.so is not a symlink (namelink)"
[[ -L "${libdir}/liblinea.so.${abi_major}" ]] || fail "no SONAME link liblinea.so.${abi_major}"
[[ -f "$(readlink -f "${libdir}/liblinea.so")" ]] || fail "liblinea.so points nowhere"
[[ -f "${prefix}/include/linea/linea.h" ]] || fail "include/linea/linea.h not installed"
for f in LineaConfig.cmake LineaConfigVersion.cmake LineaTargets.cmake; do
  [[ -f "${libdir}/cmake/Linea/${f}" ]] || fail "lib/cmake/Linea/${f} not installed"
done
[[ -f "${libdir}/pkgconfig/linea.pc" ]] || fail "lib/pkgconfig/linea.pc not installed"
# The dependencies are private to the shared object: the package must not name them.
if grep -Eqi 'opensubdiv|openmesh|eigen|nlohmann|linea_core' "${libdir}"/cmake/Linea/*.cmake; then
  grep -Eni 'opensubdiv|openmesh|eigen|nlohmann|linea_core' "${libdir}"/cmake/Linea/*.cmake >&2
  fail "the CMake package leaks a private dependency"
fi
if [[ "${expect_cli}" == 1 ]]; then
  [[ -x "${prefix}/bin/linea" ]] || fail "bin/linea (the CLI) not installed"
  "${prefix}/bin/linea" --help > /dev/null || fail "installed bin/linea --help failed"
fi
ls -lR "${prefix}"

step "configure samples/ against the package (find_package(Linea))"
cflags="${extra_flags[*]:-}"
"${cmake}" -S "${source_dir}/samples" -B "${samples_build}" \
  -DCMAKE_PREFIX_PATH="${prefix}" \
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
  -DCMAKE_C_COMPILER="${cc}" \
  -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_C_FLAGS="${cflags} -Werror" \
  -DCMAKE_EXE_LINKER_FLAGS="${cflags}"
linea_dir=$(sed -n 's/^Linea_DIR:PATH=//p' "${samples_build}/CMakeCache.txt")
[[ "$(readlink -f "${linea_dir}")" == "$(readlink -f "${libdir}/cmake/Linea")" ]] ||
  fail "find_package(Linea) found ${linea_dir}, not the scratch prefix"
"${cmake}" --build "${samples_build}"

step "run every sample (RPATH from the imported target) and check what it prints and writes"
work="${samples_build}/run"
mkdir -p "${work}"
# Runs a sample in ${work}, shows its output, and keeps it in ${out}.
run() {
  current=$1
  shift
  printf -- '-- %s: %s\n' "${current}" "$*"
  out=$(cd "${work}" && "$@") || fail "${current} exited $?: ${out:-}"
  printf '%s\n' "${out}"
}
# Fails unless the last output has a line equal to $1.
expect() { grep -qxF -- "$1" <<< "${out}" || fail "${current}: no line '$1'"; }
# The number after "$1" on the matching line of the last output.
number_after() { sed -n "s/^$1 *\([-+0-9.e]*\).*/\1/p" <<< "${out}" | head -n 1; }
# Fails unless awk finds the condition true, e.g. check_awk "0.3 < 0.4" "why".
check_awk() { awk "BEGIN { exit !($1) }" || fail "$2 ($1)"; }
# Counts of "v " and "f " lines of an OBJ file.
obj_counts() { printf '%s %s' "$(grep -c '^v ' "$1")" "$(grep -c '^f ' "$1")"; }
# With the CLI installed, `linea info` reads a written mesh back and gives its Euler characteristic.
check_mesh() {
  local file=$1 vertices=$2 faces=$3 euler=$4
  [[ -s "${file}" ]] || fail "${file} was not written"
  [[ "$(obj_counts "${file}")" == "${vertices} ${faces}" ]] ||
    fail "${file}: $(obj_counts "${file}") vertices and faces, expected ${vertices} ${faces}"
  if [[ "${expect_cli}" == 1 ]]; then
    local json
    json=$("${prefix}/bin/linea" info "${file}" --json) || fail "linea info ${file} failed"
    grep -q "\"euler_characteristic\": ${euler}," <<< "${json}" ||
      fail "${file}: Euler characteristic is not ${euler}: ${json}"
  fi
}

# 01: a cube with one sharp crease, loaded from OBJ (OpenSubdiv tags), refined to level 2.
cat > "${work}/cube.obj" << 'OBJ'
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 2 3 7 6
f 3 4 8 7
f 4 1 5 8
t crease 2/1/0 4 5 10
OBJ
run 01 "${samples_build}/01_load_refine_save" cube.obj refined.obj 2
expect "control mesh: 8 vertices, 6 faces, 12 edges, Euler characteristic 2, 1 creased edges"
expect "level 2: 98 vertices, 96 faces"
check_mesh "${work}/refined.obj" 98 96 2

# 02: a rib 0.4 high on a flat grid; the limit surface stays under the control mesh.
run 02 "${samples_build}/02_insert_rib" rib.obj
expect "rib: vertices 77 -> 98, faces 60 -> 84"
expect "control mesh height 0.400000"
limit_top=$(number_after "limit surface height")
check_awk "${limit_top} > 0.3 && ${limit_top} < 0.4" "02: the limit surface height ${limit_top}"
check_mesh "${work}/rib.obj" 98 84 1

# 03: a mixed groove, 0.4 deep in the middle, shallower towards both ends, symmetric.
run 03 "${samples_build}/03_mixed_groove"
expect "depth at column 5: 0.400000"
previous=0
for column in 2 3 4 5; do
  depth=$(number_after "depth at column ${column}:")
  mirror=$(number_after "depth at column $((10 - column)):")
  check_awk "${depth} > ${previous}" "03: the groove does not deepen towards the middle at ${column}"
  [[ "${depth}" == "${mirror}" ]] || fail "03: depth ${depth} at ${column}, ${mirror} opposite"
  previous=${depth}
done

# 04: a pattern at two selections and a generated copy three rows (33 vertices) up.
run 04 "${samples_build}/04_pattern"
expect "selected member 0 removed vertices: 13 14"
expect "selected member 1 removed vertices: 46 47"
first=$(number_after "generated member 0 removed vertices:")
second=$(number_after "generated member 1 removed vertices:")
[[ -n "${first}" && $((first + 33)) == "${second}" ]] ||
  fail "04: the generated copy removed ${second}, not ${first} + 33"
grep -q "^surface: .* Euler characteristic 1$" <<< "${out}" || fail "04: not a disc any more"

# 05: the edits applied to the host's own arrays give exactly Linea's control mesh.
run 05 "${samples_build}/05_apply_edit"
grep -q "^host mesh matches Linea's control mesh: " <<< "${out}" || fail "05: host mesh differs"

# 06: a character line 0.3 above a flat B-spline patch, nothing moved outside its area.
run 06 "${samples_build}/06_character_line" charline.bspline
expect "height at the centre: 0.300000"
grep -q "outside the area: 0$" <<< "${out}" || fail "06: control points moved outside the area"
deviation=$(number_after "target deviation")
check_awk "${deviation} < 1e-6" "06: target deviation ${deviation}"
[[ "$(head -n 1 "${work}/charline.bspline")" == "linea-bspline 1" ]] ||
  fail "06: charline.bspline is not a linea-bspline file"

# 08: every bad call fails with its status and message.
run 08 "${samples_build}/08_bad_input"
expect "every bad call failed as expected"

step "run sample 07 with the installed Python package and the installed library"
python=${LINEA_PYTHON3:-/usr/bin/python3}
python_dirs=("${prefix}"/lib/python3*/dist-packages)
[[ -f "${python_dirs[0]}/linea/__init__.py" ]] || fail "the linea Python package is not installed"
[[ -f "${python_dirs[0]}/linea/_install_layout.py" ]] || fail "linea/_install_layout.py not installed"
python_env=(env -u LINEA_LIBRARY PYTHONPATH="${python_dirs[0]}" PYTHONDONTWRITEBYTECODE=1)
if [[ -n "${LINEA_PYTHON_PRELOAD:-}" ]]; then
  python_env+=(LD_PRELOAD="${LINEA_PYTHON_PRELOAD}" ASAN_OPTIONS=detect_leaks=0)
fi
run 07 "${python_env[@]}" "${python}" "${source_dir}/samples/07_python.py" cube.obj .
loaded=$(sed -n 's/^Linea .* from \(.*\) (numpy arrays: .*)$/\1/p' <<< "${out}")
[[ "$(readlink -f "${loaded}")" == "$(readlink -f "${libdir}/liblinea.so.${abi_major}")" ]] ||
  fail "07: the package loaded ${loaded}, not the installed library"
expect "level 2: 98 vertices, 96 faces"
expect "rib: vertices 77 -> 98, faces 60 -> 84"
expect "edit applied to our own arrays matches: True"
expect "control mesh height 0.400000"
expect "history: RIB ACTIVE"
expect "undo gives back the grid: True"
expect "height at the centre: 0.300000"
check_mesh "${work}/07_refined.obj" 98 96 2
check_mesh "${work}/07_rib.obj" 98 84 1
# The installed package reads back what sample 06 (C) wrote.
run read-back "${python_env[@]}" "${python}" -c \
  "import linea; print(linea.BSpline.from_file('charline.bspline').counts)"
expect "BSplineCounts(degree_u=3, degree_v=3, count_u=12, count_v=12)"

step "compile 01_load_refine_save.c with pkg-config linea"
mkdir -p "${pc_build}"
export PKG_CONFIG_PATH="${libdir}/pkgconfig"
pkg-config --exists --print-errors linea
pc_flags=$(pkg-config --cflags --libs linea)
echo "pkg-config --cflags --libs linea: ${pc_flags}"
pc_libdir=$(pkg-config --variable=libdir linea)
[[ "$(readlink -f "${pc_libdir}")" == "$(readlink -f "${libdir}")" ]] ||
  fail "linea.pc libdir ${pc_libdir} is not ${libdir}"
# shellcheck disable=SC2086 # pkg-config output is a list of flags
"${cc}" -std=c99 -Wall -Wextra -Werror ${cflags} "${source_dir}/samples/01_load_refine_save.c" \
  -o "${pc_build}/01_load_refine_save" ${pc_flags}
run 01-pkg-config env LD_LIBRARY_PATH="${pc_libdir}${LD_LIBRARY_PATH:+:${LD_LIBRARY_PATH}}" \
  "${pc_build}/01_load_refine_save" cube.obj refined-pc.obj 1
expect "level 1: 26 vertices, 24 faces"

printf '\ninstall.consume_package: OK\n'
