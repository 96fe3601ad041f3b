#!/usr/bin/env bash
# Fetches the Debian source package of the installed MeshLab once, for the headers the MeshLab plug-in compiles against.
#
#   scripts/fetch-meshlab-source.sh           # unpack into the cache (reused when present)
#   scripts/fetch-meshlab-source.sh --check   # only say whether it is there (exit 1 if not)
#
# No Debian package ships MeshLab's headers (src/common/*.h, vcglib), so the
# plug-in in hosts/meshlab builds against the source of the very version
# that is installed. apt's ordinary client fetches it: a private deb-src
# entry (the same archive and suite as the machine's own `deb` entry) and
# private package lists live in this script's own folder under the cache,
# so nothing under /etc or /var/lib/apt changes and no root is needed.
#
# Where: $LINEA_MESHLAB_SOURCE_DIR, default ${XDG_CACHE_HOME:-$HOME/.cache}/linea/meshlab-src
# (hosts/meshlab/CMakeLists.txt looks there too).
set -euo pipefail

cache_root="${XDG_CACHE_HOME:-${HOME}/.cache}/linea"
source_dir="${LINEA_MESHLAB_SOURCE_DIR:-${cache_root}/meshlab-src}"
apt_dir="${cache_root}/meshlab-apt"
# The one header whose presence means the source is unpacked and usable.
marker="src/common/interfaces.h"

if [[ -f "${source_dir}/${marker}" ]]; then
  echo "fetch-meshlab-source: MeshLab source present in ${source_dir}"
  exit 0
fi
if [[ "${1:-}" == "--check" ]]; then
  echo "fetch-meshlab-source: MeshLab source missing (expected ${source_dir}/${marker})"
  exit 1
fi

version=$(dpkg-query -W -f='${Version}' meshlab 2> /dev/null || true)
if [[ -z "${version}" ]]; then
  echo "fetch-meshlab-source: the meshlab package is not installed; run scripts/install-deps.sh" >&2
  exit 1
fi

# The archive and suite of the machine's own `deb` entry (deb822 first, then one-line format),
# so the source comes from the same place as the installed binary.
deb822_entry() {
  local file
  for file in /etc/apt/sources.list.d/*.sources; do
    [[ -f "${file}" ]] || continue
    awk '
      /^[[:space:]]*$/ { if (deb && uri != "") { print uri, suite, key; exit } deb = 0; uri = ""; suite = ""; key = "" }
      /^Types:/        { for (i = 2; i <= NF; i++) if ($i == "deb") deb = 1 }
      /^URIs:/         { uri = $2 }
      /^Suites:/       { suite = $2 }
      /^Signed-By:/    { key = $2 }
      END              { if (deb && uri != "") print uri, suite, key }
    ' "${file}" | head -n 1
  done | head -n 1
}
one_line_entry() {
  grep -hE '^[[:space:]]*deb[[:space:]]' /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2> /dev/null |
    grep -v '\[' | awk '{ print $2, $3 }' | head -n 1
}
read -r uri suite key <<< "$(deb822_entry)" || true
if [[ -z "${uri:-}" ]]; then
  read -r uri suite <<< "$(one_line_entry)" || true
fi
if [[ -z "${uri:-}" || -z "${suite:-}" ]]; then
  echo "fetch-meshlab-source: no Debian 'deb' entry found in /etc/apt to take the archive from" >&2
  exit 1
fi
# A keyring file is reused; a key written inline in the entry is not, Debian's own keyring is.
if [[ "${key:-}" != /* ]]; then
  key=/usr/share/keyrings/debian-archive-keyring.gpg
fi

mkdir -p "${apt_dir}/sources.list.d" "${apt_dir}/lists/partial" "${apt_dir}/cache/archives/partial"
: > "${apt_dir}/sources.list"
cat > "${apt_dir}/sources.list.d/meshlab-src.sources" << EOF
Types: deb-src
URIs: ${uri}
Suites: ${suite}
Components: main
Signed-By: ${key}
EOF
apt_private=(
  -o "Dir::Etc::SourceList=${apt_dir}/sources.list"
  -o "Dir::Etc::SourceParts=${apt_dir}/sources.list.d"
  -o "Dir::State::Lists=${apt_dir}/lists"
  -o "Dir::Cache=${apt_dir}/cache"
  -o "APT::Sandbox::User=root"
)
if [[ $(id -u) -ne 0 ]]; then
  # A private lists folder needs no lock held by root.
  apt_private+=(-o "Debug::NoLocking=1")
fi

echo "fetch-meshlab-source: fetching meshlab ${version} source from ${uri} ${suite}"
apt-get "${apt_private[@]}" update
# Unpack next to the destination, then move into place, so an interrupted
# fetch never leaves a half-filled source folder that looks complete.
work="${source_dir}.partial"
rm -rf "${work}"
mkdir -p "${work}"
(cd "${work}" && apt-get "${apt_private[@]}" source "meshlab=${version}")
unpacked=$(find "${work}" -mindepth 1 -maxdepth 1 -type d -name 'meshlab-*' | head -n 1)
if [[ -z "${unpacked}" || ! -f "${unpacked}/${marker}" ]]; then
  echo "fetch-meshlab-source: the source package did not unpack into ${work}/meshlab-*/ with ${marker}" >&2
  exit 1
fi
rm -rf "${source_dir}"
mv "${unpacked}" "${source_dir}"
rm -rf "${work}"
# The package lists served this one fetch; the deb-src entry stays for the next.
rm -rf "${apt_dir}/lists" "${apt_dir}/cache"
echo "fetch-meshlab-source: MeshLab ${version} source in ${source_dir}"
