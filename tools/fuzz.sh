#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang, ASan + UBSan) in build-fuzz/ and runs each for a
# given time, keeping what they find:
#   bash tools/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]     # default 60 s, every target
# Targets: urdf mesh_stl mesh_obj mesh_dae dh pcd depth_dir rig scenario sweep.
# Per target: corpus build-fuzz/fuzz/corpus/T (seeded from fuzz/seeds.txt and
# fuzz/regressions/T, kept between runs), crashes/timeouts/OOMs build-fuzz/fuzz/crashes/T/,
# log build-fuzz/fuzz/logs/T.log; a summary line per target at the end, and the fuzzing time of
# every run so far (build-fuzz/fuzz/history.tsv). A crash is fixed in the
# code and its input committed as fuzz/regressions/T/NAME with NAME.expected (docs/reliability.md).
# CXX (default clang++-14), ARMSIGHT_FUZZ_JOBS (build parallelism, default nproc).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
secs=${1:-60}
shift || true
all=(urdf mesh_stl mesh_obj mesh_dae dh pcd depth_dir rig scenario sweep)
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=("${all[@]}")
dir=build-fuzz
out=$dir/fuzz

max_len() {
  case $1 in
    urdf|mesh_stl) echo 65536 ;;
    mesh_obj|mesh_dae|depth_dir) echo 16384 ;;
    *) echo 8192 ;;
  esac
}

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="${CXX:-clang++-14}" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DARMSIGHT_FUZZ=ON -DARMSIGHT_BUILD_TESTS=OFF \
  "${launcher[@]}" >/dev/null
cmake --build "$dir" -j"${ARMSIGHT_FUZZ_JOBS:-$(nproc)}" --target $(printf 'fuzz_%s ' "${targets[@]}")

export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=0"
export LSAN_OPTIONS="suppressions=$root/tools/sanitizer-suppressions/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
summary=()
for t in "${targets[@]}"; do
  corpus=$out/corpus/$t seeds=$out/seeds/$t crashes=$out/crashes/$t
  rm -rf "$seeds"
  mkdir -p "$corpus" "$seeds" "$crashes" "$out/logs"
  # Seeds: the bundled files fuzz/seeds.txt lists for this target, and the regressions.
  for pattern in $(awk -v t="$t" '$1 == t { for (i = 2; i <= NF; ++i) print $i }' fuzz/seeds.txt); do
    for f in $pattern; do [ -f "$f" ] && cp "$f" "$seeds/"; done
  done
  for f in fuzz/regressions/"$t"/*; do
    [ -f "$f" ] && [ "${f%.expected}" = "$f" ] && cp "$f" "$seeds/"
  done
  before=$(find "$crashes" -type f | wc -l)
  echo "fuzz: $t for ${secs} s (log $out/logs/$t.log)"
  start=$(date +%s)
  # -fork=1 with -ignore_*: one fuzzing process at a time that keeps going after a finding.
  "$dir/bin/fuzz_$t" "$corpus" "$seeds" -fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1 \
    -max_total_time="$secs" -max_len="$(max_len "$t")" -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$crashes/" -print_final_stats=1 >"$out/logs/$t.log" 2>&1 || true
  took=$(( $(date +%s) - start ))
  execs=$(grep -o '#[0-9]*' "$out/logs/$t.log" | tail -1 | tr -d '#')
  found=$(( $(find "$crashes" -type f | wc -l) - before ))
  summary+=("$(printf '%-10s %5d s %10s execs %3d new findings (%s)' "$t" "$took" "${execs:-?}" "$found" "$crashes")")
  printf '%s\t%s\t%d\t%s\t%d\n' "$(date -u +%FT%TZ)" "$t" "$took" "${execs:-0}" "$found" >>"$out/history.tsv"
done
printf '%s\n' "${summary[@]}"
# Every run of this build folder so far, per target (history.tsv: date, target, s, execs, findings).
awk -F'\t' '{ s[$2] += $3; e[$2] += $4; f[$2] += $5 }
  END { for (t in s) printf "total %-10s %6.2f h %12d execs %3d findings\n", t, s[t] / 3600, e[t], f[t] }' \
  "$out/history.tsv" | sort
