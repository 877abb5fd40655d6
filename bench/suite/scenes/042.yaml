# suite_s91357_042: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 7.795565699719902
#   tilt_azimuth_deg: 215.13388471856436
#   roll_deg: 164.0606201227729
#   depth_mm: 57.41972896532497
#   offset_mm: 7.401499656540338
#   offset_angle_deg: 350.8938177454429
#   layers: [[24.14198898574407, 42910.130806167515], [37.783787566511215, 43155.49573947848], [38.074223447744714, 6937.257637366321]]
#   bevel_angle_deg: 37.79763162916788
#   noise_std: 1.3127875674217444
#   seed: 1025904185
name: suite_s91357_042
seed: 1025904185
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.024141988985744073, k_t: 42910.130806167515}
  - {thickness: 0.03778378756651122, k_t: 43155.49573947848}
  - {thickness: 0.038074223447744714, k_t: 6937.257637366321}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 37.79763162916788,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.11092677906616331, -0.07805869270627204, -0.9907583409585783]
  roll_deg: 164.0606201227729
  standoff: 0.002
target: [0.45088327766483083, -0.0033142877321581873, 0.16220689670027727]
cameras:
  rate_hz: 30.0
  noise_std: 1.3127875674217444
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
