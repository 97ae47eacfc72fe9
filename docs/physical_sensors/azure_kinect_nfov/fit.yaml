# The parametric (fast) path fitted to the physical path by `armsight sensor azure_kinect_nfov`: paste as a scenario's `sensor:` block.
sensor:
  preset: azure_kinect_nfov
  noise_scale: 1.58144
