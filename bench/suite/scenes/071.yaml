# suite_s91357_071: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 6.850922382440045
#   tilt_azimuth_deg: 193.16513985721528
#   roll_deg: -39.97533925086745
#   depth_mm: 76.45979269378545
#   offset_mm: 4.144197966083958
#   offset_angle_deg: 163.55548553195817
#   layers: [[100.0, 14412.392007855062]]
#   bevel_angle_deg: 19.61080477174745
#   noise_std: 3.4316010859699957
#   seed: 1452901330
name: suite_s91357_071
seed: 1452901330
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 14412.392007855062}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 19.61080477174745,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.11615130571208876, -0.027168496451216908, -0.9928598828545532]
  roll_deg: -39.97533925086745
  standoff: 0.002
target: [0.43717504438027627, -0.0032500318200421874, 0.1445796308542608]
cameras:
  rate_hz: 30.0
  noise_std: 3.4316010859699957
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
