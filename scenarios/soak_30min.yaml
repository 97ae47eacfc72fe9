# Soak (docs/soak.md): 30 minutes of simulated time in realtime mode, the robot swinging all
# main axes at 10 deg/s over and over (one sine segment, ~115 periods), to show that memory and
# the time per frame stay flat. Noise-free cameras at 30 Hz and `slowdown: 4` (the tracker's
# measured time x 4 decides which frames it gets) keep the whole run under half an hour of wall
# time on a 2-core machine; resources.csv has the samples. On a loaded machine the tracker is
# slow enough here to lose the track for long stretches (docs/soak.md): a soak of memory and
# time per frame, not of accuracy.
#   nice build/bin/armsight run scenarios/soak_30min.yaml --out out/soak
name: soak_30min
extends: paper_2xr200.yaml
rig: ~
cameras:                                 # the paper's rig (rigs/paper_2xr200.yaml) at 30 Hz
  - {name: r200_front, preset: realsense_r200, rate_hz: 30, xyz: [1.3, 0.0, 1.28], rpy_deg: [0, 30, 180]}
  - {name: r200_left, preset: realsense_r200, rate_hz: 30, xyz: [0.0, 1.3, 1.28], rpy_deg: [0, 30, -90]}
sensor: {preset: ideal}
trajectory:
  start_deg: [0, 0, 0, 0, 0, 0]
  segments:
    - {type: move, to_deg: [20, 25, -15, 0, 40, 0], speed_deg_s: 30}
    - {type: sine, amplitude_deg: [25, 15, 15, 30, 25, 0], peak_speed_deg_s: [10, 10, 10, 10, 10, 0], duration_s: 1800}
timing: {mode: realtime, slowdown: 4}
duration_s: 1800
