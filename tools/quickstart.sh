#!/usr/bin/env bash
# Install dependencies, build drft (Release, build/), and run the default job:
# the seed paper's 45 deg, Fr 24.87 impact at Earth, Moon and Bennu gravity.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/install-deps.sh"
export DRFT_BUILD_DIR="${DRFT_BUILD_DIR:-$root/build}"
"$root/tools/build.sh"
drft="$DRFT_BUILD_DIR/drft"
out="${DRFT_OUT:-$root/out/quickstart}"
cd "$root"

echo
echo "== Single impacts: 45 deg, Fr 24.87 (data/configs/paper_example.json, medium data/media/paper_fit.json) =="
for g in earth moon bennu; do
  "$drft" run data/configs/paper_example.json -o "$out/paper_example_$g" --set gravity=$g \
    --set medium=paper_fit --quiet
  python3 - "$out/paper_example_$g/summary.json" "$g" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print(f"  {sys.argv[2]:6s} g={s['inputs']['gravity_mps2']:<9g} v0={s['inputs']['speed_mps']:.4g} m/s  "
      f"outcome={s['outcome']:9s} max depth={s['max_depth_over_radius']:.4f} R  "
      f"end t={s['end_time_s']:.4g} s  ({s['end_time_scaled']:.3f} sqrt(R/g))")
PY
done
echo "  files: $out/paper_example_*/summary.json and trajectory.csv"
"$drft" plot "$out/paper_example_earth" "$out/paper_example_moon" "$out/paper_example_bennu" \
  -o "$out/paper_example_collapse.png" --quiet
echo "  the three trajectories overlaid in Froude-scaled space: $out/paper_example_collapse.png"

if "$drft" map --help >/dev/null 2>&1 && [ -f data/configs/paper_map.json ]; then
  echo
  echo "== Behaviour maps: 55 angles x 65 Fr at Earth, Moon, Bennu (data/configs/paper_map.json) =="
  "$drft" map data/configs/paper_map.json -o "$out/paper_map"
  echo "  picture: $out/paper_map/map.png   table: $out/paper_map/map.csv   stats: $out/paper_map/map.json"
  echo "  explorer page (open in a browser, works offline): $out/paper_map/map.html"
fi

if [ -d "$DRFT_BUILD_DIR/python/drft" ]; then
  echo
  echo "== Python (docs/python.md) =="
  PYTHONPATH="$DRFT_BUILD_DIR/python" /usr/bin/python3 -c \
    "import drft; r = drft.run('data/configs/paper_example.json', medium='paper_fit'); print('  drft.run:', r)"
  echo "  the one line: export PYTHONPATH=$DRFT_BUILD_DIR/python   (then: /usr/bin/python3 -c 'import drft')"
fi
