# suite_s91357_044: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 1.2004924866664375
#   tilt_azimuth_deg: 1.902338477179395
#   roll_deg: -3.372067237936733
#   depth_mm: 68.38072298816695
#   offset_mm: 9.470791721630889
#   offset_angle_deg: 288.37438460207056
#   layers: [[64.67390121846832, 7727.659271050702], [35.326098781531684, 15381.306144732867]]
#   bevel_angle_deg: 40.05032996771986
#   noise_std: 3.610402880668791
#   seed: 1771105493
name: suite_s91357_044
seed: 1771105493
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.06467390121846832, k_t: 7727.659271050702}
  - {thickness: 0.03532609878153169, k_t: 15381.306144732867}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 40.05032996771986,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.020939466609719643, 0.0006954892170005856, -0.9997805034270519]
  roll_deg: -3.372067237936733
  standoff: 0.002
target: [0.45441649872110623, 0.009035498560345944, 0.1517030492845296]
cameras:
  rate_hz: 30.0
  noise_std: 3.610402880668791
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
