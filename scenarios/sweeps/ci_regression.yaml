# The CI regression check: a small deterministic (lockstep) sweep compared run by run with a
# stored baseline; exit code 3 when a metric got worse. See docs/sweeps.md.
#   armsight sweep scenarios/sweeps/ci_regression.yaml --out out/ci --jobs 2
# After an intended change in accuracy, rewrite the baseline on purpose and commit it:
#   armsight sweep scenarios/sweeps/ci_regression.yaml --out out/ci --resume --update-baseline
name: ci_regression
base: ../paper_2xr200.yaml
set: {timing.mode: lockstep, duration_s: 1}   # 61 frames: the move away from home
axes:
  - name: tracker
    key: tracker.method
    values: [paper, articulated]
  - name: sensor
    values:
      structured_light: {rig: rigs/paper_2xr200.yaml}
      tof: {rig: rigs/tof_2x.yaml, tracker.articulated.smooth_depth: false}
repetitions: 2
curves:
  - {x: tracker, y: joint_rms_deg_mean, group: [sensor]}
regression:
  baseline: ../baselines/ci_regression.csv      # relative to this file
  tolerances:
    joint_rms_deg_mean: {abs: 0.05, rel: 0.25}
    tcp_rms_mm: {abs: 0.5, rel: 0.25}
    lost_events: {abs: 0}
