#!/usr/bin/env bash
# Runs every bundled scenario (scenarios/*.yaml) in lockstep with the given armsight binary and
# prints one digest line per output file that lockstep makes deterministic
# (tools/lockstep_digest.py), so that two builds can be compared byte for byte:
#
#   tools/lockstep_outputs.sh OLD/build/bin/armsight /tmp/old > old.txt
#   tools/lockstep_outputs.sh build/bin/armsight /tmp/new > new.txt && diff old.txt new.txt
#
# soak_30min runs its first 20 s only (the rest is the same loop). Also digests a 3-frame
# `armsight render` of paper_2xr200. Takes about 10 minutes on 2 cores.
set -euo pipefail
bin=$(realpath "$1"); out=$2
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
for s in "$root"/scenarios/*.yaml; do
  name=$(basename "$s" .yaml)
  extra=()
  [ "$name" = soak_30min ] && extra=(--set duration_s=20)
  rm -rf "$out/$name"
  "$bin" run "$s" --out "$out/$name" --set timing.mode=lockstep "${extra[@]}" --quiet >"$out/$name.log" 2>&1 ||
    echo "# $name exited $?" >&2
done
rm -rf "$out/render"
"$bin" render "$root/scenarios/paper_2xr200.yaml" --out "$out/render" --frames 3 >"$out/render.log" 2>&1
/usr/bin/python3 "$root/tools/lockstep_digest.py" "$out"
