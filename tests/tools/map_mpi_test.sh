#!/usr/bin/env bash
# MPI invariance of drft map: `mpirun -np K drft map` writes the same map.csv (and the same
# paths for map.html) as the threaded run, for a full and an adaptive map (registered in tests.cmake when
# DRFT_WITH_MPI is ON).   usage: map_mpi_test.sh DRFT_BINARY MPIEXEC NP SCRATCH_DIR
set -euo pipefail
drft="$1"; mpiexec="$2"; np="$3"; dir="$4"
rm -rf "$dir"; mkdir -p "$dir"
cat > "$dir/config.json" <<'JSON'
{
  "gravity": ["earth", "moon", "bennu"],
  "projectile": { "radius_m": 0.00808, "density_kgpm3": 2500 },
  "medium": "generic_li2013",
  "map": { "froude": { "min": 3.553, "max": 24.87, "count": 11 },
           "angle_deg": { "min": 20, "max": 70, "count": 9 } }
}
JSON
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
for mode in full adaptive; do
  set_mode=(--set "map.refine.mode=$mode" --set map.refine.coarse_step=4)
  "$drft" map "$dir/config.json" -o "$dir/threads_$mode" --threads 2 -q "${set_mode[@]}"
  "$mpiexec" -np "$np" --oversubscribe "$drft" map "$dir/config.json" -o "$dir/mpi_$mode" --threads 1 -q \
    "${set_mode[@]}"
  cmp "$dir/threads_$mode/map.csv" "$dir/mpi_$mode/map.csv"
  # The explorer page's paths: every rank's cases, merged by rank 0 (no rank files left).
  cmp "$dir/threads_$mode/map_trajectories.json" "$dir/mpi_$mode/map_trajectories.json"
  test -s "$dir/mpi_$mode/map.html"
  ! ls "$dir/mpi_$mode" | grep -q rank
  python3 - "$dir/mpi_$mode/map.json" "$np" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert j["timings"]["ranks"] == int(sys.argv[2]), j["timings"]
assert j["counts"]["cells"] == 3 * 99, j["counts"]
PY
  echo "map_mpi_test: $mode map identical with $np ranks"
done
