#!/usr/bin/env bash
# Re-make a shipped calibrated medium from scratch and compare it with the shipped file.
#   tools/check_calibration.sh                       data/configs/calibrate_sphere.json vs data/media/dem2d_sphere.json
#   tools/check_calibration.sh CONFIG MEDIUM [-j N]  any config / medium pair
# The calibration runs in a fresh work directory (no --resume), so every bed and plate run is recomputed.
# Everything in the two files must be equal except the run's own record (provenance.metadata: versions,
# git hash, creation time; provenance.wall_seconds). Exit 0 when they agree, 1 when they differ, 2 for bad
# usage, 3 when the calibration itself fails. Needs a built drft (tools/build.sh) and python3.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
config="$root/data/configs/calibrate_sphere.json"
shipped="$root/data/media/dem2d_sphere.json"
if [ $# -ge 2 ] && [ "${1#-}" = "$1" ]; then config="$1"; shipped="$2"; shift 2; fi
case "${1:-}" in -h|--help) sed -n '2,8p' "$0"; exit 0 ;; esac
drft="${DRFT_BIN:-${DRFT_BUILD_DIR:-$root/build}/drft}"
for f in "$config" "$shipped" "$drft"; do
  [ -e "$f" ] || { echo "check_calibration: $f not found" >&2; exit 2; }
done

work="$(mktemp -d "${TMPDIR:-/tmp}/drft_check_calibration.XXXXXX")"
echo "check_calibration: $config -> $work/medium.json (work directory kept on failure)"
start=$(date +%s)
"$drft" calibrate "$config" --work "$work" -o "$work/medium.json" "$@" || exit 3
echo "check_calibration: calibration took $(( $(date +%s) - start )) s"

python3 - "$shipped" "$work/medium.json" <<'EOF' || { echo "check_calibration: kept $work" >&2; exit 1; }
import json, sys

def load(path):
    with open(path) as f:
        m = json.load(f)
    for key in ("metadata", "wall_seconds"):
        m.get("provenance", {}).pop(key, None)
    return m

def diff(a, b, path, out):
    if type(a) != type(b):
        out.append(f"{path}: {a!r} vs {b!r}")
    elif isinstance(a, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                out.append(f"{path}.{k}: only in {'shipped' if k in a else 'new'} file")
            else:
                diff(a[k], b[k], f"{path}.{k}", out)
    elif isinstance(a, list) and len(a) == len(b):
        for i, (x, y) in enumerate(zip(a, b)):
            diff(x, y, f"{path}[{i}]", out)
    elif a != b:
        out.append(f"{path}: {a!r} vs {b!r}")

shipped, new = load(sys.argv[1]), load(sys.argv[2])
out = []
diff(shipped, new, "$", out)
if out:
    print(f"check_calibration: {len(out)} differences (shipped vs new):", *out[:40], sep="\n  ")
    sys.exit(1)
print("check_calibration: identical to the shipped file (apart from provenance.metadata and wall_seconds)")
EOF
rm -rf "$work"
