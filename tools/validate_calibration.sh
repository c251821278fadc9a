#!/usr/bin/env bash
# DRFT vs DEM on the paper's corner cases (docs/validation.md): for Fr 5 and 24 at 20, 45 and 70 deg
# (Earth), `drft dem impact` on a DEM bed and `drft run` with a calibrated medium, then a Markdown table
# of outcomes and maximum depths.
#   tools/validate_calibration.sh BED.bed [--medium FILE] [--also FILE] [--out DIR]
#     BED       a bed of the calibration's material, e.g. WORK/bed_main.bed of `drft calibrate`
#     --medium  the medium of the DRFT column (default data/media/dem2d_sphere.json)
#     --also    a second medium for extra DRFT columns, e.g. WORK/alpha_table_medium.json (raw table)
#     --out     output directory (default out/validation): one sub-directory per case and model, table.md
# The DRFT projectile uses the DEM projectile's sphere mass (docs/calibration.md section 2); the DEM side
# uses data/configs/dem_impact_paper_sphere.json (R = 8.075 mm, 2500 kg/m^3, dt 1e-5 s). DRFT_JOBS (default:
# the number of cores) DEM impacts run at a time. Needs a built drft (tools/build.sh) and python3.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
usage() { sed -n '2,12p' "$0"; }
bed="" medium="$root/data/media/dem2d_sphere.json" also="" out="out/validation"
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --medium) medium="${2:?--medium needs a file}"; shift 2 ;;
    --also) also="${2:?--also needs a file}"; shift 2 ;;
    --out) out="${2:?--out needs a directory}"; shift 2 ;;
    -*) echo "validate_calibration: unknown option $1" >&2; usage >&2; exit 2 ;;
    *) [ -z "$bed" ] || { echo "validate_calibration: one bed only" >&2; exit 2; }; bed="$1"; shift ;;
  esac
done
[ -n "$bed" ] || { usage >&2; exit 2; }
drft="${DRFT_BIN:-${DRFT_BUILD_DIR:-$root/build}/drft}"
jobs="${DRFT_JOBS:-$(nproc)}"
for f in "$bed" "$medium" ${also:+"$also"} "$drft"; do
  [ -e "$f" ] || { echo "validate_calibration: $f not found" >&2; exit 2; }
done
bed="$(realpath "$bed")"  # config-relative paths would be resolved against data/configs/
medium="$(realpath "$medium")"
[ -z "$also" ] || also="$(realpath "$also")"
mkdir -p "$out"

radius=0.008075
sphere_mass=$(python3 -c "import math; print(repr(4 / 3 * math.pi * $radius**3 * 2500))")
cases=()
for fr in 5 24; do for a in 20 45 70; do cases+=("${fr}_${a}"); done; done

dem_case() {  # CASE
  local fr="${1%_*}" a="${1#*_}"
  "$drft" dem impact "$root/data/configs/dem_impact_paper_sphere.json" -o "$out/dem_$1" -q --set "bed=$bed" \
    --set "launch.froude=$fr" --set "launch.angle_deg=$a" --set output.frame_every_s=0 --set output.frames=none
}
drft_case() {  # CASE MEDIUM PREFIX
  local fr="${1%_*}" a="${1#*_}"
  "$drft" run "$root/data/configs/paper_example.json" -o "$out/$3_$1" -q --set "medium=$2" \
    --set "projectile={\"radius_m\":$radius,\"mass_per_length_kgpm\":$sphere_mass,\"mass_convention\":\"sphere_monolayer\",\"inertia_factor\":0.4}" \
    --set "launch.froude=$fr" --set "launch.angle_deg=$a" --set gravity=earth
}

start=$(date +%s)
running=0
for c in "${cases[@]}"; do
  drft_case "$c" "$medium" drft
  [ -z "$also" ] || drft_case "$c" "$also" also
  echo "validate_calibration: DEM impact Fr ${c%_*}, ${c#*_} deg"
  dem_case "$c" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then wait -n; running=$((running - 1)); fi
done
wait
echo "validate_calibration: ${#cases[@]} DEM impacts in $(( $(date +%s) - start )) s"

python3 - "$out" "$bed" "$medium" "$also" "${cases[@]}" <<'PY'
import json, os, sys
out, bed, medium, also, cases = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5:]

def load(kind, case):
    with open(os.path.join(out, f"{kind}_{case}", "summary.json")) as f:
        return json.load(f)

head = "| Fr | angle | DEM outcome (reason) | DEM max depth / R | DRFT outcome | DRFT max depth / R | DRFT / DEM |"
rule = "|---|---|---|---|---|---|---|"
if also:
    head += " 2nd medium outcome | max depth / R | / DEM |"
    rule += "---|---|---|"
rows = [head, rule]
for case in cases:
    fr, angle = case.split("_")
    d, r = load("dem", case), load("drft", case)
    dd, rd = d["max_depth_over_radius"], r["max_depth_over_radius"]
    row = f"| {fr} | {angle} | {d['outcome']} ({d['reason']}) | {dd:.2f} | {r['outcome']} | {rd:.2f} | {rd / dd:.2f} |"
    if also:
        t = load("also", case)
        td = t["max_depth_over_radius"]
        row += f" {t['outcome']} | {td:.2f} | {td / dd:.2f} |"
    rows.append(row)
table = "\n".join(rows) + "\n"
notes = f"Bed: {bed}\nDRFT medium: {medium}\n" + (f"Second medium: {also}\n" if also else "")
with open(os.path.join(out, "table.md"), "w") as f:
    f.write(notes + "\n" + table)
print(table, end="")
PY
