# paper_reproduction.yaml on the physical sensor path (sensor.physics: true): the R200s' depth
# matched from rendered infrared images, the Kinect v2s' from correlation samples. The committed
# result is in docs/paper_reproduction_physical/; docs/physical_sensors.md compares the two.
#   build/bin/armsight sweep scenarios/sweeps/paper_reproduction_physical.yaml --out out/paper_reproduction_physical --jobs 2
name: paper_reproduction_physical
base: speed_base.yaml                 # relative to this file
set: {timing.mode: realtime, sensor.physics: true}   # for every run
axes:
  - name: joint_speed_deg_s           # peak speed of joints 1-5 (one 2 s sine period)
    values: [0, 1, 2, 5, 10, 30, 90, 180]
    sets:                             # amplitude = peak speed / (2 pi / 2 s)
      trajectory.segments.0.peak_speed_deg_s: "[x, x, x, x, x, 0]"
      trajectory.segments.0.amplitude_deg: "[x/pi, x/pi, x/pi, x/pi, x/pi, 0]"
  - name: tracker
    key: tracker.method
    values: [paper, articulated]
  - name: sensor
    values:                           # each name sets several keys (here one)
      structured_light: {rig: ../rigs/paper_2xr200.yaml}   # relative to the base scenario (sweeps/)
      tof: {rig: ../rigs/tof_2x.yaml, tracker.articulated.smooth_depth: false}
repetitions: 2                        # seeds base_seed + 0..1 (base_seed: the scenario's seed)
curves:
  - {x: joint_speed_deg_s, y: joint_rms_deg_mean, group: [tracker, sensor], x_scale: symlog, y_scale: log,
     title: "Joint error (mean RMS of joints 1-5) against joint speed, realtime"}
  - {x: joint_speed_deg_s, y: tcp_rms_mm, group: [tracker, sensor], x_scale: symlog, y_scale: log,
     title: "TCP position error against joint speed, realtime"}
  - {x: joint_speed_deg_s, y: frames_dropped, group: [tracker, sensor], x_scale: symlog,
     title: "Frames dropped (of 121 at 60 Hz R200 / 61 at 30 Hz ToF): the tracker was busy"}
