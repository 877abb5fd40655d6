# suite_s91357_085: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 0.6992778698195927
#   tilt_azimuth_deg: 289.1370869842018
#   roll_deg: -11.058305894015774
#   depth_mm: 54.17976814944958
#   offset_mm: 13.852534351718857
#   offset_angle_deg: 135.66303598144805
#   layers: [[51.21955476702682, 41957.48597020231], [48.78044523297318, 36136.33285379673]]
#   bevel_angle_deg: 35.4337901725776
#   noise_std: 3.5201856053668075
#   seed: 1169144243
name: suite_s91357_085
seed: 1169144243
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.051219554767026824, k_t: 41957.48597020231}
  - {thickness: 0.04878044523297318, k_t: 36136.33285379673}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 35.4337901725776,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.004000961601548588, -0.011529945460068856, -0.9999255235586052]
  roll_deg: -11.058305894015774
  standoff: 0.002
target: [0.4403084893870342, -0.010305262019069995, 0.16589624614270515]
cameras:
  rate_hz: 30.0
  noise_std: 3.5201856053668075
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
