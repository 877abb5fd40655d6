# suite_s91357_047: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 7.187464575623235
#   tilt_azimuth_deg: 95.42284072932007
#   roll_deg: 170.5058903880722
#   depth_mm: 63.55607167390394
#   offset_mm: 10.856412745441038
#   offset_angle_deg: 213.29712232241945
#   layers: [[100.0, 22651.49661406567]]
#   bevel_angle_deg: 37.917723156514924
#   noise_std: 2.862979334603936
#   seed: 1828234684
name: suite_s91357_047
seed: 1828234684
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 22651.49661406567}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 37.917723156514924,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.011824126611116424, 0.12455619757873522, -0.992142098529546]
  roll_deg: 170.5058903880722
  standoff: 0.002
target: [0.44018382680499923, 0.013829852314704653, 0.15779377946638298]
cameras:
  rate_hz: 30.0
  noise_std: 2.862979334603936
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
