#!/usr/bin/env bash
# Compiles include/linea/linea.h on its own as strict C99 and as C++17 (syntax only).
# usage: check_header.sh <c-compiler> <c++-compiler> <include-dir> <scratch-dir>
set -euo pipefail
cc=$1 cxx=$2 include_dir=$3 scratch=$4
mkdir -p "${scratch}"

# The header comes first so that it must be self-contained.
cat > "${scratch}/header_c99.c" <<'SRC'
#include <linea/linea.h>
#include <linea/linea.h> /* include guard */
int main(void) {
  linea_surface surface = NULL;
  linea_status status = linea_surface_refine(surface, 1);
  return status == LINEA_OK ? 1 : 0;
}
SRC
cp "${scratch}/header_c99.c" "${scratch}/header_cxx.cpp"

run() { echo "+ $*"; "$@"; }
run "${cc}" -std=c99 -pedantic -Wall -Wextra -Werror -Wstrict-prototypes -fsyntax-only \
  -I"${include_dir}" "${scratch}/header_c99.c"
run "${cc}" -std=c99 -pedantic -Wall -Wextra -Werror -DLINEA_STATIC -fsyntax-only \
  -I"${include_dir}" "${scratch}/header_c99.c"
run "${cxx}" -std=c++17 -pedantic -Wall -Wextra -Werror -fsyntax-only \
  -I"${include_dir}" "${scratch}/header_cxx.cpp"
echo "abi.header_c99: linea.h compiles as C99 and C++17"
