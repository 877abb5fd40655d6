# suite_s91357_060: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 0.012390084017919634
#   tilt_azimuth_deg: 178.41043798197813
#   roll_deg: -1.1368063551839214
#   depth_mm: 52.358481943279536
#   offset_mm: 4.071185649900766
#   offset_angle_deg: 166.00822781460883
#   layers: [[7.234559046541698, 5647.701164470572], [81.53070779159131, 27343.723241079282], [11.234733161866998, 13291.989416739832]]
#   bevel_angle_deg: 29.960055590355296
#   noise_std: 1.133956939610195
#   seed: 1306398862
name: suite_s91357_060
seed: 1306398862
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.007234559046541697, k_t: 5647.701164470572}
  - {thickness: 0.08153070779159131, k_t: 27343.723241079282}
  - {thickness: 0.011234733161867, k_t: 13291.989416739832}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 29.960055590355296,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.0002161645436742991, 5.9986116609672955e-06, -0.9999999766184531]
  roll_deg: -1.1368063551839214
  standoff: 0.002
target: [0.44603828661207484, -0.0009840275952125864, 0.16764236731168528]
cameras:
  rate_hz: 30.0
  noise_std: 1.133956939610195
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
