#!/usr/bin/env bash
# Build the libFuzzer targets (tests/fuzz/) with clang + ASan + UBSan into build-fuzz/ and run
# them for SECONDS in total, split evenly between the targets.
#   tools/fuzz.sh SECONDS [TARGET...]     TARGET: fuzz_config fuzz_medium fuzz_bed fuzz_checkpoint fuzz_set
#                                         (default: all)
# Seed corpus: data/configs, data/media, the bad-input corpus and tests/fuzz/seeds; the working
# corpus grows in build-fuzz/corpus/TARGET. Saved regressions in tests/fuzz/regressions/TARGET/
# are replayed first. A crash, sanitizer report, leak or timeout leaves the input in
# build-fuzz/artifacts/TARGET/ and makes the script exit 1.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ $# -lt 1 ] || ! [[ "$1" =~ ^[0-9]+$ ]]; then
  sed -n '2,9p' "$0" >&2
  exit 2
fi
total="$1"; shift
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(fuzz_config fuzz_medium fuzz_bed fuzz_checkpoint fuzz_set)
build="${DRFT_FUZZ_BUILD_DIR:-$root/build-fuzz}"
jobs="${DRFT_JOBS:-$(nproc)}"

CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DDRFT_BUILD_FUZZ=ON -DDRFT_SANITIZE=address,undefined -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link" \
  -DDRFT_WITH_MPI=OFF -DDRFT_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j "$jobs" --target "${targets[@]}"

seed() {  # seed <target> <dir>: copy the seed files for one target
  local t="$1" d="$2"
  mkdir -p "$d"
  case "$t" in
    fuzz_config) cp "$root"/data/configs/*.json "$root"/tests/data/bad_configs/*.json "$d"/ ;;
    fuzz_medium) cp "$root"/data/media/*.json "$root"/tests/data/bad_configs/*medium*.json "$d"/ ;;
    fuzz_bed) cp "$root"/tests/fuzz/seeds/bed/* "$root"/tests/data/bad_configs/*.bed \
                 "$root"/tests/data/bad_configs/*.txt "$d"/
              head -c 20000 "$root/data/beds/dem_small.bed" > "$d/dem_small_head.bed" ;;
    fuzz_checkpoint) cp "$root"/tests/fuzz/seeds/checkpoint/* "$d"/ ;;
    fuzz_set) cp "$root"/tests/fuzz/seeds/set/* "$d"/ ;;
  esac
}

per=$(( total / ${#targets[@]} ))
status=0
export ASAN_OPTIONS="${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/tools/lsan.supp:print_suppressions=0}"
for t in "${targets[@]}"; do
  bin="$build/fuzz/$t"
  corpus="$build/corpus/$t"
  art="$build/artifacts/$t"
  mkdir -p "$art"
  seed "$t" "$corpus"
  reg="$root/tests/fuzz/regressions/$t"
  if [ -d "$reg" ] && [ -n "$(ls -A "$reg" 2>/dev/null)" ]; then
    echo "== $t: replaying $(ls "$reg" | wc -l) regression inputs"
    "$bin" -runs=0 "$reg"/* >/dev/null 2>"$art/regressions.log" || { cat "$art/regressions.log" >&2; status=1; }
  fi
  [ "$per" -gt 0 ] || continue
  echo "== $t: fuzzing for ${per} s (corpus $(ls "$corpus" | wc -l) files)"
  log="$art/fuzz.log"
  if ! "$bin" "$corpus" -max_total_time="$per" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
        -artifact_prefix="$art/" -print_final_stats=1 >"$log" 2>&1; then
    status=1
    echo "$t: FINDING (see $art/ and $log)" >&2
    grep -m5 -E "ERROR|runtime error|SUMMARY|Test unit written" "$log" >&2 || true
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$log" | sed "s/^/  $t /" || true
  echo "  $t corpus now $(ls "$corpus" | wc -l) files"
done
exit $status
