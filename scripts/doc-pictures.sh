#!/usr/bin/env bash
# Makes the pictures of docs/pictures with the linea command: one per feature class, plus the demo's.
#
#   scripts/doc-pictures.sh [path/to/linea] [out-dir]     # defaults: build/src/cli/linea docs/pictures
set -euo pipefail

linea=${1:-build/src/cli/linea}
out=${2:-docs/pictures}
work=$(mktemp -d)
trap 'rm -rf "${work}"' EXIT
mkdir -p "${out}"

# A 10 x 6 grid of unit quads bent gently about the y axis (z = 0.03 x²);
# vertex (column c, row r) is 11 r + c.
python3 - "${work}/grid.obj" <<'PY'
import sys
W, H = 10, 6
with open(sys.argv[1], "w") as f:
    for r in range(H + 1):
        for c in range(W + 1):
            x, y = c - W / 2, r - H / 2
            f.write(f"v {x} {y} {0.03 * x * x}\n")
    for r in range(H):
        for c in range(W):
            a = r * (W + 1) + c + 1
            f.write(f"f {a} {a + 1} {a + W + 2} {a + W + 1}\n")
PY

# Row 3 from column 2 to 8, and a tent 1.4 wide and 0.6 high.
directrix=35,36,37,38,39,40,41
tent="-0.7,0,0;-0.35,0,0.6;0.35,0,0.6;0.7,0,0"
camera="3.5,-11,8;0,0,0"
for class in rib groove bump cavity; do
  "${linea}" sweep -i "${work}/grid.obj" -o "${work}/${class}.obj" --class "${class}" \
    --directrix "${directrix}" --section "${tent}"
  "${linea}" render "${work}/${class}.obj" -o "${out}/class_${class}_mean.png" --map mean \
    --range 1.5 --levels 3 --size 400x260 --camera "${camera}"
done

# The demo's models.
"${linea}" demo --out "${work}/demo" > /dev/null
cp "${work}/demo/vase_rib.png" "${out}/vase_rib_mean.png"
"${linea}" render "${work}/demo/vase_control.obj" -o "${out}/vase_isophote_stripes.png" \
  --map isophote --stripes --levels 3 --size 480x360
"${linea}" render "${work}/demo/door_panel_groove.obj" -o "${out}/door_panel_groove_gaussian.png" \
  --map gaussian --range 0.2 --levels 1 --size 480x360
echo "doc-pictures: wrote ${out}"
