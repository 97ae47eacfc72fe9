# Sweeps of noise: joint and TCP error against the depth noise (zero to four times the
# presets' published models: structured-light disparity noise, ToF axial noise) and against the
# distance to the cameras (camera_distance_scale: each camera moved along its own axis; 1 is the
# paper's layout), for both sensors and both trackers. Report: docs/noise_sweep/report.md.
#   armsight sweep scenarios/sweeps/noise.yaml --out out/noise --jobs 2
name: noise
base: ../paper_2xr200.yaml
set: {timing.mode: lockstep, duration_s: 1}   # 61 frames: the move away from home at 30 deg/s
axes:
  - name: noise_scale
    key: sensor.noise_scale
    values: [0, 1, 2, 4]
  - name: distance_scale                       # 1: the paper's layout
    key: camera_distance_scale
    values: [0.75, 1, 1.5]
  - name: sensor
    values:
      structured_light: {rig: rigs/paper_2xr200.yaml}
      tof: {rig: rigs/tof_2x.yaml, tracker.articulated.smooth_depth: false}
  - name: tracker
    key: tracker.method
    values: [paper, articulated]
repetitions: 1
curves:
  - {name: articulated_joint_vs_noise, x: noise_scale, y: joint_rms_deg_mean, group: [sensor, distance_scale],
     where: {tracker: articulated}, y_scale: log, title: "Articulated tracker: joint error (mean RMS, joints 1-5) against noise"}
  - {name: articulated_tcp_vs_noise, x: noise_scale, y: tcp_rms_mm, group: [sensor, distance_scale],
     where: {tracker: articulated}, y_scale: log, title: "Articulated tracker: TCP error against noise"}
  - {name: paper_joint_vs_noise, x: noise_scale, y: joint_rms_deg_mean, group: [sensor, distance_scale],
     where: {tracker: paper}, y_scale: log, title: "Paper tracker: joint error (mean RMS, joints 1-5) against noise"}
  - {name: joint_vs_distance, x: distance_scale, y: joint_rms_deg_mean, group: [tracker, sensor],
     where: {noise_scale: 1}, y_scale: log, title: "Joint error against camera distance, published noise"}
