# The paper's placement question answered from physics: two cameras at 90 deg (the paper's rig,
# chosen "since the influence of the illumination disturbance by the projected structured lights
# is minimized"), two at 60 deg, or three at 60 deg (the paper's proposal), each with R200s,
# Kinect v1s and Kinect v2s, on the physical sensor path (every camera's dots or modulated light
# land in the others' images) beside the parametric one. Per run: the share of the robot's pixels
# that returned a depth (robot_fill), the depth's RMS error on the robot, joint and TCP error.
# Report: docs/camera_placement/report.md.
#   armsight sweep scenarios/sweeps/camera_placement.yaml --out out/placement --jobs 2
name: camera_placement
base: ../paper_2xr200.yaml
set: {timing.mode: lockstep, duration_s: 2}   # the move away from home at 30 deg/s
axes:
  - name: placement
    values:
      2x90: {rig: rigs/paper_2xr200.yaml}
      2x60: {rig: rigs/two_cameras_60deg.yaml}
      3x60: {rig: rigs/three_cameras_60deg.yaml}
  - name: camera
    values:
      r200: {camera_preset: realsense_r200}
      kinect_v1: {camera_preset: kinect_v1}
      kinect_v2: {camera_preset: kinect_v2, tracker.articulated.smooth_depth: false}
  - name: path
    values:
      parametric: {sensor.physics: false}
      physical: {sensor.physics: true}
repetitions: 1
curves:
  - {name: robot_fill, x: placement, y: robot_fill, group: [camera, path],
     title: "Share of the robot's pixels with a depth"}
  - {name: robot_depth_rms, x: placement, y: robot_depth_rms_mm, group: [camera, path],
     title: "Depth RMS error on the robot [mm]"}
  - {name: joint_error, x: placement, y: joint_rms_deg_mean, group: [camera, path], y_scale: log,
     title: "Joint error (mean RMS, joints 1-5) [deg]"}
  - {name: tcp_error, x: placement, y: tcp_rms_mm, group: [camera, path], y_scale: log,
     title: "TCP error [mm]"}
