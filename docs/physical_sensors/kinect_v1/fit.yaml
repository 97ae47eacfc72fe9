# The parametric (fast) path fitted to the physical path by `armsight sensor kinect_v1`: paste as a scenario's `sensor:` block.
sensor:
  preset: kinect_v1
  noise_model: disparity
  structured_light:
    disparity_sigma_px: 0.0627604
    oblique_start_deg: 72.5
    oblique_full_deg: 90
    albedo_full_drop: 0.02
    albedo_no_drop: 0.07
