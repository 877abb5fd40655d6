# suite_s91357_031: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 4.068517703725752
#   tilt_azimuth_deg: 267.87517744935445
#   roll_deg: 178.471558503288
#   depth_mm: 59.82084427455642
#   offset_mm: 6.194344773831837
#   offset_angle_deg: 356.8428907402393
#   layers: [[100.0, 12759.538402257513]]
#   bevel_angle_deg: 27.88141093562885
#   noise_std: 2.681605620777547
#   seed: 2102559807
name: suite_s91357_031
seed: 2102559807
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 12759.538402257513}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 27.88141093562885,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.0026305649277116455, -0.07090058701539606, -0.997479918037969]
  roll_deg: 178.471558503288
  standoff: 0.002
target: [0.45602749553043664, -0.003901043721777906, 0.16028941071795413]
cameras:
  rate_hz: 30.0
  noise_std: 2.681605620777547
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
