# suite_s91357_093: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 2.190771384284047
#   tilt_azimuth_deg: 36.07825002420097
#   roll_deg: -95.72030623950378
#   depth_mm: 86.26913109900072
#   offset_mm: 3.0571643025916018
#   offset_angle_deg: 10.218548334135292
#   layers: [[100.0, 15806.872568603409]]
#   bevel_angle_deg: 38.12810374135949
#   noise_std: 1.2429436610850972
#   seed: 1264883063
name: suite_s91357_093
seed: 1264883063
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 15806.872568603409}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 38.12810374135949,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.030895461968261498, 0.022511398677072622, -0.9992690865624582]
  roll_deg: -95.72030623950378
  standoff: 0.002
target: [0.4556729372172865, 0.001399825071868596, 0.13387469879735395]
cameras:
  rate_hz: 30.0
  noise_std: 1.2429436610850972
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
