# The parametric (fast) path fitted to the physical path by `armsight sensor realsense_d435`: paste as a scenario's `sensor:` block.
sensor:
  preset: realsense_d435
  noise_model: disparity
  structured_light:
    disparity_sigma_px: 0.064882
    oblique_start_deg: 80
    oblique_full_deg: 90
    albedo_full_drop: 0
    albedo_no_drop: 0.01
