#!/usr/bin/env bash
# MPI invariance of drft dem map: `mpirun -np K drft dem map` writes the same map.csv and case
# trajectories as the threaded run (registered in tests.cmake when DRFT_WITH_MPI is ON).
#   usage: dem_map_mpi_test.sh DRFT_BINARY MPIEXEC NP SOURCE_DIR SCRATCH_DIR
set -euo pipefail
drft="$1"; mpiexec="$2"; np="$3"; src="$4"; dir="$5"
rm -rf "$dir"; mkdir -p "$dir"
python3 - "$src/tests/data/dem_map" "$dir/config.json" <<'PY'
import json, sys
data, out = sys.argv[1], sys.argv[2]
c = json.load(open(data + "/tiny_map.json"))
c["bed"]["config"] = data + "/tiny_bed.json"
json.dump(c, open(out, "w"), indent=2)
PY
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
"$drft" dem map "$dir/config.json" -o "$dir/threads" --threads 2 -q --no-pictures
"$mpiexec" -np "$np" --oversubscribe "$drft" dem map "$dir/config.json" -o "$dir/mpi" --threads 1 -q --no-pictures
cmp "$dir/threads/map.csv" "$dir/mpi/map.csv"
cmp "$dir/threads/cases/earth/a60.00_fr12.000_p1/trajectory.csv" "$dir/mpi/cases/earth/a60.00_fr12.000_p1/trajectory.csv"
python3 - "$dir/mpi/map.json" "$np" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert j["timings"]["ranks"] == int(sys.argv[2]), j["timings"]
assert j["counts"]["cases"] == 16, j["counts"]
PY
ls "$dir/mpi" | grep -q 'checkpoint\.rank' && { echo "dem_map_mpi_test: a rank checkpoint was left behind"; exit 1; }
[ -f "$dir/mpi/map.checkpoint" ] || { echo "dem_map_mpi_test: the finished map lost its checkpoint"; exit 1; }
echo "dem_map_mpi_test: identical with $np ranks"
