# The paper's static test (paper_2xr200_static.yaml) tracked with the settings for a still scene:
# finer link models and distance fields (2 mm), every link an equal share of the observed points,
# and the filter's still model beside the one-model filter's 3 rad/s^2 moving model (the agile
# default moving model is for joints that move). On this scene joint 4's error goes from
# 0.307 deg RMS (a bias of -0.26 deg) to 0.145 deg, 1.15x the Cramer-Rao bound
# (docs/performance.md, "A still scene"). An update costs about what the default's does; the
# tracker takes ~6 s longer to set up.
name: paper_2xr200_static_precise
extends: paper_2xr200_static.yaml
tracker:
  method: articulated
  articulated:
    model_resolution_m: 0.002
    field_voxel_m: 0.002
    link_balanced_thinning: true
    process_acceleration_std_deg_s2: 171.8873385   # 3 rad/s^2, the default before session 32
    still_acceleration_std_deg_s2: 5.73
