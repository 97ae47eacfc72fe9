# The paper's layout and motion (paper_2xr200.yaml) seen by two Kinect v2 Time-of-Flight cameras.
name: tof_2x
extends: paper_2xr200.yaml
rig: rigs/tof_2x.yaml
tracker:
  articulated: {smooth_depth: false}     # Kinect v2 noise is low: smoothing costs more than it gains
