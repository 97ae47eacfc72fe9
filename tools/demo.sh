#!/usr/bin/env bash
# README's first command: install what is missing, build (Release), run the default scenario and
# point at its report. Usage: bash tools/demo.sh [OUT_DIR]   (default: out/default)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/default}
bash tools/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
# The bundled IRB 120 (ABB's CAD) with the gripper: link cloud models and kinematics at a working pose.
build/bin/armsight model --robot robots/irb120_cad --tool gripper --q 20,30,10,0,40,45 --out "$out/model" --force
# The default scenario: the paper's two R200 cameras, the robot moving, the articulated tracker
# scored against the simulator's truth (about 1.5 minutes on 2 cores). --force: a rerun replaces
# the earlier result (only once the new one is complete).
build/bin/armsight run scenarios/paper_2xr200.yaml --out "$out/paper_2xr200" --force
echo
echo "Robot model report: $out/model/report.md (picture: $out/model/preview.png)"
echo "Tracking report:    $out/paper_2xr200/report.md"
echo "  plots:            $out/paper_2xr200/plots/joint_error.png, tcp_error.png"
echo "  overlays:         $out/paper_2xr200/overlays/ (the model at the estimate over the captured depth)"
