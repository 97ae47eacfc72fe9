# Two structured-light cameras 60 deg apart (the placement sweep, scenarios/sweeps/
# camera_placement.yaml, between the paper's 90 deg pair and its proposed three at 60 deg): same
# height, distance and pitch as paper_2xr200.yaml; azimuths 0 (in front) and +60 deg.
cameras:
  - name: r200_front
    preset: realsense_r200
    xyz: [1.3, 0.0, 1.28]
    rpy_deg: [0, 30, 180]
  - name: r200_left
    preset: realsense_r200
    xyz: [0.65, 1.1258, 1.28]
    rpy_deg: [0, 30, -120]
