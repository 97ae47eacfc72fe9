# The reality gap: joint and TCP error when the tracker's belief differs from the truth, one
# error class at a time (extrinsics, intrinsics, time, kinematics, model, clutter, compliant
# joints sagging under gravity while the encoders read the motors), and two
# "realistic cell" rows that combine what a careful integrator would still have: with the camera
# poses measured by hand, and with them calibrated in the loop (`armsight calibrate`'s robot-as-
# target method on the scenario's own frames). docs/reality_gap.md explains each key; the
# report is docs/reality_gap_sweep/report.md.
#   armsight sweep scenarios/sweeps/reality_gap.yaml --out out/reality_gap --jobs 2
name: reality_gap
base: ../paper_2xr200.yaml
set: {timing.mode: lockstep, duration_s: 1.5, tracker.method: articulated}   # the move from home, then the sine
axes:
  - name: gap
    values:
      truth: {}
      extrinsics_2mm: {belief.extrinsics.error_mm: 2}
      extrinsics_5mm: {belief.extrinsics.error_mm: 5}
      extrinsics_10mm: {belief.extrinsics.error_mm: 10}
      extrinsics_0.2deg: {belief.extrinsics.error_deg: 0.2}
      extrinsics_0.5deg: {belief.extrinsics.error_deg: 0.5}
      extrinsics_1deg: {belief.extrinsics.error_deg: 1}
      calibrated_robot: {belief.extrinsics: {calibrate: robot, error_mm: 30, error_deg: 3}}
      focal_1pct: {belief.intrinsics.focal_error_pct: 1}
      principal_point_3px: {belief.intrinsics.principal_point_error_px: 3}
      stagger_5ms: {belief.time.stagger_s: 0.005}
      stagger_16ms: {belief.time.stagger_s: 0.016}
      latency_30ms: {belief.time.latency_s: 0.03}
      latency_100ms: {belief.time.latency_s: 0.1}
      links_1mm: {belief.robot.link_error_mm: 1}
      links_3mm: {belief.robot.link_error_mm: 3}
      zeros_0.2deg: {belief.robot.joint_zero_error_deg: 0.2}
      zeros_1deg: {belief.robot.joint_zero_error_deg: 1}
      as_built_robot: {robot.path: ../robots/irb120_as_built, belief.robot.model: ../robots/irb120}
      cable_and_payload:
        belief.robot.unmodelled:
          - {name: cable_bundle, link: link_3, shape: cylinder, radius: 0.02, length: 0.3, xyz: [0.05, 0, 0.125], rpy_deg: [0, 90, 0]}
          - {name: payload, link: link_6, shape: box, size: [0.08, 0.1, 0.06], xyz: [0.04, 0, 0]}
      clutter:
        environment.obstacles:
          - {name: parts_bin, shape: box, size: [0.3, 0.2, 0.12], xyz: [0.45, -0.25, 0.06]}
          - {name: bottle, shape: cylinder, radius: 0.04, length: 0.25, xyz: [0.35, 0.25, 0.125]}
          - {name: fixture, shape: box, size: [0.15, 0.15, 0.2], xyz: [0.55, 0.15, 0.1]}
      realistic_cell_measured:
        belief.extrinsics: {error_mm: 5, error_deg: 0.5}
        belief.intrinsics: {focal_error_pct: 0.5, principal_point_error_px: 2}
        belief.time: {stagger_s: 0.002, jitter_s: 0.001, latency_s: 0.03}
        belief.robot: {link_error_mm: 0.5, joint_zero_error_deg: 0.1}
      realistic_cell_calibrated:
        belief.extrinsics: {calibrate: robot, error_mm: 30, error_deg: 3}
        belief.intrinsics: {focal_error_pct: 0.5, principal_point_error_px: 2}
        belief.time: {stagger_s: 0.002, jitter_s: 0.001, latency_s: 0.03}
        belief.robot: {link_error_mm: 0.5, joint_zero_error_deg: 0.1}
      encoders: {tracker.prior.std_deg: 0.05}                      # joint encoders fused (0.05 deg), rigid arm
      gravity_sag_encoders: {tracker.prior.std_deg: 0.05, belief.robot.joint_stiffness_nm_per_rad: 3000}
      gravity_sag_dynamic: {physics.mode: dynamic, tracker.prior.std_deg: 0.05, belief.robot.joint_stiffness_nm_per_rad: 3000}
repetitions: 2
curves:
  - {x: gap, y: joint_rms_deg_mean, y_scale: log,
     title: "Joint error (mean RMS, joints 1-5) for each gap between the tracker's belief and the truth"}
  - {x: gap, y: tcp_rms_mm, y_scale: log, title: "TCP error for each gap between belief and truth"}
  - {x: gap, y: frames_wrong_unflagged, title: "Frames confidently wrong (a scored joint > 5 deg off, no flag)"}
