# The parametric (fast) path fitted to the physical path by `armsight sensor realsense_r200`: paste as a scenario's `sensor:` block.
sensor:
  preset: realsense_r200
  noise_model: disparity
  structured_light:
    disparity_sigma_px: 0.116554
    oblique_start_deg: 65
    oblique_full_deg: 90
    albedo_full_drop: 0.04
    albedo_no_drop: 0.13
