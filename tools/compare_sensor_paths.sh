#!/usr/bin/env bash
# Runs every bundled scenario (scenarios/*.yaml) on the parametric and on the physical sensor
# path (--set sensor.physics=true) and prints one markdown table: per scenario and path the
# joint RMS of each joint beside its two Cramér–Rao bounds (independent pixels, and from the
# error covariance as produced: summary.json's cramer_rao.rms_deg and measured_rms_deg), TCP RMS,
# lost events, the robot's fill and depth RMS. soak_30min runs its first 20 s.
#
#   tools/compare_sensor_paths.sh build/bin/armsight /tmp/paths > table.md
#
# About 13 minutes on 2 cores (two scenarios at a time). docs/physical_sensors.md has the result.
set -euo pipefail
bin=$(realpath "$1"); out=$2
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
run() {  # scenario path
  local s=$1 name extra=()
  name=$(basename "$s" .yaml)
  [ "$name" = soak_30min ] && extra=(--set duration_s=20)
  "$bin" run "$s" --out "$out/$name/$path" --force --quiet "${extra[@]}" "${set[@]}" \
    >"$out/$name.$path.log" 2>&1 || echo "# $name ($path) exited $?" >&2
}
for path in parametric physical; do
  set=(); [ "$path" = physical ] && set=(--set sensor.physics=true)
  n=0
  for s in "$root"/scenarios/*.yaml; do
    run "$s" &
    n=$((n + 1)); [ $((n % 2)) = 0 ] && wait
  done
  wait
done
/usr/bin/python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
def fmt(v, d=3):
    return "-" if v is None else f"{v:.{d}f}"
print("| scenario | path | joint RMS [deg] (1..6) | bound, independent pixels [deg] | bound, error as produced [deg] | TCP RMS [mm] | lost events | robot fill | depth RMS on the robot [mm] |")
print("|---|---|---|---|---|---|---|---|---|")
for name in sorted(os.listdir(out)):
    for path in ("parametric", "physical"):
        f = os.path.join(out, name, path, "summary.json")
        if not os.path.isfile(f):
            continue
        j = json.load(open(f))
        cr = j.get("cramer_rao", {})
        js = " ".join(fmt(x) for x in j["joint_rms_deg"])
        b = " ".join(fmt(x, 4) for x in cr.get("rms_deg", []))
        m = " ".join(fmt(x, 4) for x in cr.get("measured_rms_deg", []))
        print(f"| {name} | {path} | {js} | {b} | {m} | {fmt(j['tcp_rms_mm'], 2)} | {j['lost_events']} | {fmt(j.get('robot_fill'))} | {fmt(j.get('robot_depth_rms_mm'), 2)} |")
PY
