# The parametric (fast) path fitted to the physical path by `armsight sensor kinect_v2`: paste as a scenario's `sensor:` block.
sensor:
  preset: kinect_v2
  noise_scale: 1.24788
