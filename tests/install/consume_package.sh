#!/usr/bin/env bash
# Installs the build tree into a scratch prefix and consumes it the way a user would:
# find_package(Linea) from samples/, and pkg-config linea for a plain compiler call.
#
# usage: consume_package.sh <build-dir> <source-dir> <prefix> <cmake> <c-compiler> <abi-major>
#                           <expect-cli: 0|1> [extra C flags for sanitizer builds...]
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

step "run the samples (RPATH from the imported target)"
"${samples_build}/refine_cube" || fail "refine_cube exited $?"
"${samples_build}/bad_input" || fail "bad_input exited $?"

step "compile refine_cube.c with pkg-config linea"
mkdir -p "${pc_build}"
export PKG_CONFIG_PATH="${libdir}/pkgconfig"
pkg-config --exists --print-errors linea
pc_flags=$(pkg-config --cflags --libs linea)
echo "pkg-config --cflags --libs linea: ${pc_flags}"
pc_libdir=$(pkg-config --variable=libdir linea)
[[ "$(readlink -f "${pc_libdir}")" == "$(readlink -f "${libdir}")" ]] ||
  fail "linea.pc libdir ${pc_libdir} is not ${libdir}"
# shellcheck disable=SC2086 # pkg-config output is a list of flags
"${cc}" -std=c99 -Wall -Wextra -Werror ${cflags} "${source_dir}/samples/refine_cube.c" \
  -o "${pc_build}/refine_cube" ${pc_flags}
LD_LIBRARY_PATH="${pc_libdir}${LD_LIBRARY_PATH:+:${LD_LIBRARY_PATH}}" "${pc_build}/refine_cube" ||
  fail "refine_cube built with pkg-config exited $?"

printf '\ninstall.consume_package: OK\n'
