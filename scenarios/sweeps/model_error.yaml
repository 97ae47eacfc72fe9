# The tracker's model against the robot's real shape: ABB's CAD (robots/irb120_cad) is the true
# robot, and the tracker holds (a) the same CAD, (b) the CAD while the robot carries a cable
# bundle and a payload the model lacks, (c) the CAD's coarse convex hulls (simplified meshes,
# 4-20 mm median off), (d) the procedural model (1-10 mm median, 4-45 mm p90, link 2 missing a
# side). Each is also run with the model's accuracy stated (tracker.articulated.model_accuracy_m:
# the gate widened, the model refined from the data, the std with the model's error in it).
# The surface distances are in docs/model_error_sweep/report.md; docs/model_error.md explains.
#   armsight sweep scenarios/sweeps/model_error.yaml --out out/model_error --jobs 2
name: model_error
base: ../paper_2xr200.yaml
set:
  timing.mode: lockstep
  robot.path: ../robots/irb120_cad
  trajectory:
    start_deg: [20, 25, -15, 0, 40, 0]
    segments:
      - {type: sine, amplitude_deg: [14.32, 14.32, 14.32, 14.32, 14.32, 0], peak_speed_deg_s: [45, 45, 45, 45, 45, 0], duration_s: 2}
  duration_s: 2
axes:
  - name: model
    values:
      cad: {}
      cad_stated_5mm: {tracker.articulated.model_accuracy_m: 0.005}
      cables_and_payload:
        belief.robot.unmodelled: &unmodelled
          - {name: cable_bundle, link: link_3, shape: cylinder, radius: 0.02, length: 0.3, xyz: [0.05, 0, 0.125], rpy_deg: [0, 90, 0]}
          - {name: payload, link: link_6, shape: box, size: [0.08, 0.1, 0.06], xyz: [0.04, 0, 0]}
      cables_and_payload_stated:
        belief.robot.unmodelled: *unmodelled
        tracker.articulated.model_accuracy_m: 0.02
      hulls: {belief.robot.model: ../robots/irb120_cad/simplified/irb120_cad_hulls.urdf}
      hulls_stated: {belief.robot.model: ../robots/irb120_cad/simplified/irb120_cad_hulls.urdf, tracker.articulated.model_accuracy_m: 0.02}
      procedural: {belief.robot.model: ../robots/irb120}
      procedural_stated: {belief.robot.model: ../robots/irb120, tracker.articulated.model_accuracy_m: 0.02}
repetitions: 1
curves:
  - {x: model, y: joint_rms_deg_mean, y_scale: log,
     title: "Joint error (mean RMS, joints 1-5): the CAD robot tracked with each model"}
  - {x: model, y: tcp_rms_mm, y_scale: log, title: "TCP error for each model of the CAD robot"}
  - {x: model, y: frames_wrong_unflagged, title: "Frames confidently wrong (a scored joint > 5 deg off, no flag)"}
