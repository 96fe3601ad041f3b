#!/usr/bin/env bash
# Regenerates the ABI baseline tests/abi/linea.abi from the current sources.
#
#   tests/abi/update-baseline.sh [BUILD_DIR]
#
# Builds the `linea` target in BUILD_DIR (default: build-abi/ at the top of the tree,
# configured RelWithDebInfo; an existing build tree works too, since cmake/LineaAbi.cmake
# compiles the C API layer with -g in every build type) and dumps its ABI with abidw,
# using the same options as the abi.compatible test. Run it when the ABI changed on
# purpose: after a reviewed compatible change, or after bumping LINEA_VERSION_MAJOR
# (and the project's major version, which is the SONAME). Commit the new linea.abi.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source_dir=$(cd "${here}/../.." && pwd)
build_dir=${1:-${source_dir}/build-abi}
jobs=${LINEA_JOBS:-2}

for tool in abidw abidiff cmake python3; do
  command -v "${tool}" > /dev/null ||
    { echo "update-baseline.sh: ${tool} not found (scripts/install-deps.sh installs it)" >&2; exit 1; }
done

if [[ ! -f "${build_dir}/CMakeCache.txt" ]]; then
  cmake -S "${source_dir}" -B "${build_dir}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DLINEA_BUILD_DOCS=OFF -DLINEA_ABI_DEBUG_INFO=ON
fi
cmake --build "${build_dir}" --target linea -j"${jobs}"

library=$(find "${build_dir}" -name 'liblinea.so.*.*' -type f -print -quit)
[[ -n "${library}" ]] || { echo "update-baseline.sh: no liblinea.so.* in ${build_dir}" >&2; exit 1; }

old=$(mktemp)
trap 'rm -f "${old}"' EXIT
[[ -f "${here}/linea.abi" ]] && cp "${here}/linea.abi" "${old}"
python3 "${here}/check_abi.py" dump --library "${library}" \
  --headers-dir "${source_dir}/include/linea" --source-dir "${source_dir}" \
  --out "${here}/linea.abi"
if [[ -s "${old}" ]]; then
  echo "changes from the previous baseline:"
  abidiff "${old}" "${here}/linea.abi" || true
fi
echo "now review and commit tests/abi/linea.abi"
