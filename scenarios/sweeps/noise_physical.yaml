# The noise sweep (noise.yaml) on the physical sensor path: there the noise is not a scale but
# follows from the light: the ambient infrared (electrons per ms on a white surface: 4 is a dim
# room, 40 a bright one, 400 daylight through a window) and the distance to the cameras
# (camera_distance_scale: each camera moved along its own axis; 1 is the paper's layout), for
# both sensors, articulated tracker. Report: docs/noise_physical/report.md.
#   armsight sweep scenarios/sweeps/noise_physical.yaml --out out/noise_physical --jobs 2
name: noise_physical
base: ../paper_2xr200.yaml
set: {timing.mode: lockstep, duration_s: 1, sensor.physics: true}   # 61 frames: the move away from home
axes:
  - name: ambient_e_per_ms
    key: sensor.physical.ambient_e_per_ms
    values: [4, 40, 400]
  - name: distance_scale                       # 1: the paper's layout
    key: camera_distance_scale
    values: [0.75, 1, 1.5]
  - name: sensor
    values:
      structured_light: {rig: rigs/paper_2xr200.yaml}
      tof: {rig: rigs/tof_2x.yaml, tracker.articulated.smooth_depth: false}
repetitions: 1
curves:
  - {name: joint_vs_ambient, x: ambient_e_per_ms, y: joint_rms_deg_mean, group: [sensor, distance_scale],
     x_scale: symlog, y_scale: log, title: "Physical sensors: joint error (mean RMS, joints 1-5) against ambient light"}
  - {name: depth_rms_vs_ambient, x: ambient_e_per_ms, y: robot_depth_rms_mm, group: [sensor, distance_scale],
     x_scale: symlog, title: "Physical sensors: depth RMS on the robot against ambient light [mm]"}
  - {name: fill_vs_ambient, x: ambient_e_per_ms, y: robot_fill, group: [sensor, distance_scale],
     x_scale: symlog, title: "Physical sensors: share of the robot's pixels with a depth"}
