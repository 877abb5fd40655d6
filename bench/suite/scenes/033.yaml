# suite_s91357_033: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 1.991097464122002
#   tilt_azimuth_deg: 242.11803168404282
#   roll_deg: 89.84915980055501
#   depth_mm: 89.76610971145377
#   offset_mm: 18.836376144112762
#   offset_angle_deg: 275.41225210231823
#   layers: [[18.492810253984818, 6063.091628914586], [58.48233107321806, 7424.595904180282], [23.024858672797123, 20950.94082178585]]
#   bevel_angle_deg: 29.35991109485484
#   noise_std: 3.7112864752075447
#   seed: 630593346
name: suite_s91357_033
seed: 630593346
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.018492810253984818, k_t: 6063.091628914586}
  - {thickness: 0.05848233107321806, k_t: 7424.595904180282}
  - {thickness: 0.023024858672797122, k_t: 20950.94082178585}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 29.35991109485484,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.01624818856368113, -0.030710855763221058, -0.9993962375888202]
  roll_deg: 89.84915980055501
  standoff: 0.002
target: [0.4503085364108436, 0.01598676078714015, 0.12968338024599682]
cameras:
  rate_hz: 30.0
  noise_std: 3.7112864752075447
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
