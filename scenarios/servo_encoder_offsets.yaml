# Visual servoing (docs/servo.md). The robot's encoders are off by up to 2 deg and its joints sag
# under gravity, neither of which its controller knows. Commanded to a joint target through its
# encoders alone (open loop), it misses the target by those errors; servoed on the cameras'
# estimate (the paper's title: the measured joint pose drives the robot), it reaches the target to
# within the tracker's accuracy. `armsight run` reports both (report.md, summary.json "servo",
# servo.csv, plots/servo_tcp_error.png).
#   build/bin/armsight run scenarios/servo_encoder_offsets.yaml --out out/servo
name: servo_encoder_offsets
robot: {path: ../robots/irb120_cad}
rig: rigs/paper_2xr200.yaml
environment:
  table: {size: [1.2, 0.8, 0.75], offset_xy: [0.1, 0.0]}
joints_deg: [0, 10, -5, 0, 30, 0]        # the start, as the encoders read it
duration_s: 5
belief:
  robot:
    encoder_offset_deg: [1.5, -2.0, 1.5, 2.0, -2.0, 0]   # encoder reading minus the true motor angle
    joint_stiffness_nm_per_rad: 3000                      # the links sag past their motors
servo:
  target_deg: [20, 25, -15, 0, 40, 0]    # a joint target (or target_tcp: {xyz: [...], rpy_deg: [...]})
  gain: 2                                # 1/s
  max_velocity_deg_s: 30
  max_acceleration_deg_s2: 120
  dead_band_deg: 0.05
  settle_band_mm: 2                      # settling time: the TCP within this of the target to the end
tracker:
  method: articulated
timing: {mode: lockstep, slowdown: 1}
scoring:
  joints: [1, 2, 3, 4, 5]                # joint 6 of a bare flange is not observable
seed: 1
