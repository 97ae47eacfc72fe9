# The reference paper's setup: the IRB 120 on a table, watched by two RealSense R200
# structured-light cameras at 90 deg (rigs/paper_2xr200.yaml), with a representative motion:
# from the start pose to a working pose, then all main axes swinging at 30 deg/s.
# README's first command runs it:  build/bin/armsight run scenarios/paper_2xr200.yaml --out out/paper_2xr200
name: paper_2xr200
robot: {path: ../robots/irb120_cad}          # no tool: joint 6 only turns the flange disc
rig: rigs/paper_2xr200.yaml
environment:
  table: {size: [1.2, 0.8, 0.75], offset_xy: [0.1, 0.0]}
trajectory:
  start_deg: [0, 0, 0, 0, 0, 0]
  segments:
    - {type: move, to_deg: [20, 25, -15, 0, 40, 0], speed_deg_s: 30}
    - {type: sine, amplitude_deg: [25, 15, 15, 30, 25, 0], peak_speed_deg_s: [30, 30, 30, 30, 30, 0], duration_s: 8}
    - {type: hold, duration_s: 1}
tracker:
  method: articulated                    # or paper (the reference paper's per-link ICP)
  # The R200's depth noise (~4.4 mm at 1.5 m) biases the fit as its variance: average each pixel
  # with its four neighbours first (docs/journal/performance.md, "Session 30"). ToF depth: leave it off.
  articulated: {smooth_depth: true}
timing: {mode: lockstep, slowdown: 1}    # realtime: the tracker's speed decides which frames it gets
scoring:
  joints: [1, 2, 3, 4, 5]                # joint 6 of a bare flange is not observable by any camera
seed: 1
