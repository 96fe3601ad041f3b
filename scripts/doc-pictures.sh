#!/usr/bin/env bash
# Makes the pictures of docs/pictures with the linea command: one per feature class, a deviation
# map, a character line on a B-spline before and after, its light lines, plus the demo's.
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
# A boss and a pocket inside the 4 x 2 outline round the grid's centre (on the surface).
outline="-2,-1,0.12;2,-1,0.12;2,1,0.12;-2,1,0.12"
"${linea}" sweep -i "${work}/grid.obj" -o "${work}/boss.obj" --class boss --closed-section \
  --section "${outline}" --directrix-curve "0,0,0;0,0,0.6" --crease 2
"${linea}" sweep -i "${work}/grid.obj" -o "${work}/pocket.obj" --class pocket --closed-section \
  --section "${outline}" --directrix-curve "0,0,0;0,0,0.3;0,0,0.6" --k0 1 --k1 0.5 \
  --no-height-scaling
for class in boss pocket; do
  "${linea}" render "${work}/${class}.obj" -o "${out}/class_${class}_mean.png" --map mean \
    --range 1.5 --levels 3 --size 400x260 --camera "${camera}"
done

# How far the rib moved the surface: the distance of the rib's limit surface to the bare grid's.
"${linea}" render "${work}/rib.obj" -o "${out}/rib_deviation.png" --map deviation \
  --reference "${work}/grid.obj" --levels 3 --size 400x260 --camera "${camera}"

# A character line on a flat 10 x 10 B-spline patch, inside a circle of radius 3.5 that stays put:
# the exact Gaussian curvature before and after, then highlight lines and isophotes after.
"${linea}" bspline make --degree 3 --controls 16,16 --extent 10,10 -o "${work}/flat.bspline" \
  > /dev/null
circle="8.5,5,0;8.031,6.75,0;6.75,8.031,0;5,8.5,0;3.25,8.031,0;1.969,6.75,0;1.5,5,0"
circle="${circle};1.969,3.25,0;3.25,1.969,0;5,1.5,0;6.75,1.969,0;8.031,3.25,0;8.5,5,0"
"${linea}" charline --input "${work}/flat.bspline" --target "3.5,5,0.25;5,5,0.4;6.5,5,0.25" \
  --limiting "${circle}" --output "${work}/charline.bspline" > /dev/null
patch_camera="11,-9,9;5,5,0"
for stage in flat charline; do
  "${linea}" render "${work}/${stage}.bspline" -o "${out}/bspline_${stage}_gaussian.png" \
    --map gaussian --range 0.03 --samples 96 --size 400x300 --camera "${patch_camera}"
done
"${linea}" render "${work}/charline.bspline" -o "${out}/bspline_charline_highlight.png" \
  --map highlight --light 1,0,0 --light-point 0,5,3 --lines 11 --samples 96 --size 400x300 \
  --camera "${patch_camera}"
"${linea}" render "${work}/charline.bspline" -o "${out}/bspline_charline_isophotes.png" \
  --map isophote --stripes --range 0.3 --light 1,0.5,0.6 --samples 96 --size 400x300 \
  --camera "${patch_camera}"

# The demo's models.
"${linea}" demo --out "${work}/demo" > /dev/null
cp "${work}/demo/vase_rib.png" "${out}/vase_rib_mean.png"
"${linea}" render "${work}/demo/vase_control.obj" -o "${out}/vase_isophote_stripes.png" \
  --map isophote --stripes --levels 3 --size 480x360
"${linea}" render "${work}/demo/door_panel_groove.obj" -o "${out}/door_panel_groove_gaussian.png" \
  --map gaussian --range 0.2 --levels 1 --size 480x360
echo "doc-pictures: wrote ${out}"
