# The paper's layout and motion (paper_2xr200.yaml) seen by two Kinect v2 Time-of-Flight cameras.
name: tof_2x
extends: paper_2xr200.yaml
rig: rigs/tof_2x.yaml
tracker:
  # Kinect v2 noise is low: smoothing costs more than it gains. A moving wrist mixes the camera's
  # phase captures and moves some of its depth by centimetres: continue each fit with a 1 cm
  # loss (docs/journal/performance.md, "Session 33").
  articulated: {smooth_depth: false, fine_loss_scale_m: 0.01}
