# suite_s91357_078: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 4.398412122378021
#   tilt_azimuth_deg: 259.60920360386575
#   roll_deg: 152.69140805987604
#   depth_mm: 68.6871946679889
#   offset_mm: 3.978490009298603
#   offset_angle_deg: 119.75395092907875
#   layers: [[29.433672207478203, 8910.557925352967], [26.239906186554094, 7257.641418704165], [44.3264216059677, 25689.76241310664]]
#   bevel_angle_deg: 19.856686394824777
#   noise_std: 2.731204224985138
#   seed: 1433115021
name: suite_s91357_078
seed: 1433115021
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.029433672207478202, k_t: 8910.557925352967}
  - {thickness: 0.026239906186554095, k_t: 7257.641418704165}
  - {thickness: 0.044326421605967704, k_t: 25689.76241310664}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 19.856686394824777,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.013832148293000708, -0.0754336921202419, -0.9970548780115912]
  roll_deg: 152.69140805987604
  standoff: 0.002
target: [0.4470792821466451, -0.008625471840522602, 0.15180300786059742]
cameras:
  rate_hz: 30.0
  noise_std: 2.731204224985138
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
