# suite_s91357_072: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 1.3251927015774765
#   tilt_azimuth_deg: 227.47437666165484
#   roll_deg: -142.3998159447958
#   depth_mm: 69.36420652353448
#   offset_mm: 7.465783436037099
#   offset_angle_deg: 50.78680340849303
#   layers: [[26.145374517654144, 15645.787597460636], [58.48685413359037, 5925.912610684853], [15.367771348755483, 39419.96663287233]]
#   bevel_angle_deg: 25.259966228979305
#   noise_std: 2.497471765295491
#   seed: 162883721
name: suite_s91357_072
seed: 162883721
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.026145374517654144, k_t: 15645.787597460636}
  - {thickness: 0.05848685413359037, k_t: 5925.912610684853}
  - {thickness: 0.015367771348755483, k_t: 39419.96663287233}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 25.259966228979305,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.015631940303497266, -0.017043960321086873, -0.9997325371612755]
  roll_deg: -142.3998159447958
  standoff: 0.002
target: [0.45363659369955456, -0.006965881305591568, 0.15067913190925752]
cameras:
  rate_hz: 30.0
  noise_std: 2.497471765295491
  background: 200
  needle_grey: 40
  edge_grey: 150
  left:
    name: left
    width: 640
    height: 480
    fx: 1200.0
    fy: 1200.0
    cx: 319.5
    cy: 239.5
    position: [0.375, -0.322, 0.172]
    look_at: [0.45, 0.0, 0.172]
    up: [0.0, 0.0, 1.0]
  right:
    name: right
    width: 640
    height: 480
    fx: 1200.0
    fy: 1200.0
    cx: 319.5
    cy: 239.5
    position: [0.525, -0.322, 0.172]
    look_at: [0.45, 0.0, 0.172]
    up: [0.0, 0.0, 1.0]
physics: {spacing: 0.0005, cut_rule: sharp_edge, max_depth: 0.095}
controller: {}
