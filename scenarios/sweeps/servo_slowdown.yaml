# Visual servoing against the tracker's speed (docs/servo.md, report: docs/servo_slowdown/report.md):
# the servo scenario in realtime mode with the tracker slowed 1x .. 16x (its measured compute time
# times the slowdown decides when an estimate is ready, and so the loop's rate and latency), with
# and without latency compensation, at the bundled gain (2/s) and a stiffer one (6/s).
#   build/bin/armsight sweep scenarios/sweeps/servo_slowdown.yaml --out out/servo_slowdown --jobs 1
name: servo_slowdown
base: ../servo_encoder_offsets.yaml
set: {timing.mode: realtime}
axes:
  - name: slowdown
    key: timing.slowdown
    values: [1, 2, 4, 8, 16]
  - name: gain
    key: servo.gain
    values: [2, 6]
  - name: latency_compensation
    key: servo.latency_compensation
    values: [true, false]
repetitions: 1
curves:
  - {x: slowdown, y: servo_settling_time_s, group: [gain, latency_compensation], x_scale: symlog, title: "settling time (TCP within 2 mm)"}
  - {x: slowdown, y: servo_final_tcp_error_mm, group: [gain, latency_compensation], x_scale: symlog, title: "final TCP error"}
  - {x: slowdown, y: servo_rms_tcp_error_mm, group: [gain, latency_compensation], x_scale: symlog, title: "RMS TCP error"}
  - {x: slowdown, y: tracker_ms_median, group: [gain, latency_compensation], x_scale: symlog, title: "tracker time per update (measured)"}
