#!/usr/bin/env bash
# Installs the Debian packages that Linea's build, tests and docs need, when missing.
#
#   scripts/install-deps.sh            # as root, or through sudo
#   scripts/install-deps.sh --check    # only list what is missing (exit 1 if anything is)
#
# The package list lives here and nowhere else (the Makefile and CI call this script).
set -euo pipefail

LINEA_PACKAGES=(
  # toolchain and build
  g++ cmake make pkg-config ccache binutils python3
  # libraries (find_package in CMakeLists.txt)
  libosd-dev libeigen3-dev libopenmesh-dev nlohmann-json3-dev libcli11-dev libfmt-dev libstb-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # docs (Doxygen without dot) and the ABI baseline check (abidw, abidiff)
  doxygen abigail-tools
  # fuzzing and ThreadSanitizer (make fuzz, make tsan): clang with libFuzzer and its sanitizer runtimes
  clang libclang-rt-14-dev
  # MeshLab filter plug-in (hosts/meshlab): MeshLab, the Qt 5 and GLEW headers it was built
  # with, Xvfb for the headless meshlabserver test, dpkg-dev to unpack its source package
  meshlab qtbase5-dev libqt5opengl5-dev libqt5xmlpatterns5-dev libglew-dev xvfb xauth dpkg-dev
  # python bindings (tests with pytest; numpy arrays when numpy is installed)
  python3-pytest python3-numpy
)

missing=()
for package in "${LINEA_PACKAGES[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "${package}" 2>/dev/null || true)
  if [[ "${status}" != "install ok installed" ]]; then
    missing+=("${package}")
  fi
done

# MeshLab's headers come from its Debian source package, fetched once into a cache.
fetch_meshlab_source() {
  "$(dirname "${BASH_SOURCE[0]}")/fetch-meshlab-source.sh" "$@"
}

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#LINEA_PACKAGES[@]} packages are installed"
  fetch_meshlab_source "${1:-}"
  exit $?
fi
echo "install-deps: missing: ${missing[*]}"
if [[ "${1:-}" == "--check" ]]; then
  exit 1
fi

if [[ $(id -u) -eq 0 ]]; then
  as_root=(env)
elif command -v sudo > /dev/null; then
  as_root=(sudo env)
else
  echo "install-deps: not root and no sudo: install the packages above by hand" >&2
  exit 1
fi

"${as_root[@]}" DEBIAN_FRONTEND=noninteractive apt-get update
"${as_root[@]}" DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
  "${missing[@]}"
echo "install-deps: installed ${missing[*]}"
fetch_meshlab_source
