# Collision awareness (docs/safety.md). The robot swings its arm towards negative y and back; a
# person's forearm (a capsule, 9 cm thick) reaches in from that side at 0.9 m/s into the robot's
# path, holds there for two seconds and withdraws. The points the tracked robot does not explain
# (observed cloud minus the posed robot minus the table) are the person; speed and separation
# monitoring (ISO/TS 15066) slows and stops the robot before it reaches them, and resumes when
# they are gone. `--set safety.enabled=false` runs the same scenario monitored only: the arm
# strikes the person (summary.json "safety".contacts_with_people).
#   build/bin/armsight run scenarios/human_enters_workspace.yaml --out out/human
name: human_enters_workspace
robot: {path: ../robots/irb120_cad}
rig: rigs/paper_2xr200.yaml
environment:
  table: {size: [1.2, 0.8, 0.75], offset_xy: [0.1, 0.0]}
  occluders:
    - name: person_forearm
      shape: capsule
      radius: 0.045
      length: 0.35
      path:                              # the capsule along y (its z axis turned onto -y), tip first
        - {t: 0.0, xyz: [0.38, -1.6, 0.5], rpy_deg: [90, 0, 0]}
        - {t: 1.2, xyz: [0.38, -0.45, 0.5], rpy_deg: [90, 0, 0]}
        - {t: 3.5, xyz: [0.38, -0.45, 0.5], rpy_deg: [90, 0, 0]}
        - {t: 4.5, xyz: [0.38, -1.6, 0.5], rpy_deg: [90, 0, 0]}
trajectory:
  start_deg: [20, 25, -15, 0, 40, 0]
  segments:
    - {type: move, to_deg: [-55, 25, -15, 0, 40, 0], speed_deg_s: 30}
    - {type: hold, duration_s: 0.5}
    - {type: move, to_deg: [20, 25, -15, 0, 40, 0], speed_deg_s: 30}
duration_s: 7
safety:
  enabled: true
  human_speed_m_s: 1.6                   # ISO 13855
  reaction_time_s: 0.1                   # + one frame period
  stopping_time_s: 0.25
  intrusion_distance_m: 0.05
  uncertainty_m: 0.02
tracker:
  method: articulated
timing: {mode: lockstep, slowdown: 1}
scoring:
  joints: [1, 2, 3, 4, 5]
seed: 1
