# suite_s91357_032: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 4.797905402372706
#   tilt_azimuth_deg: 42.41993791304699
#   roll_deg: 118.2715423346325
#   depth_mm: 53.263150618790974
#   offset_mm: 3.542074046672281
#   offset_angle_deg: 92.7588208885339
#   layers: [[60.85775055545873, 5423.920680814757], [39.14224944454127, 15707.36894223223]]
#   bevel_angle_deg: 36.0765869014715
#   noise_std: 2.326898805227726
#   seed: 1633394634
name: suite_s91357_032
seed: 1633394634
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.06085775055545873, k_t: 5423.920680814757}
  - {thickness: 0.03914224944454127, k_t: 15707.36894223223}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 36.0765869014715,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.061745818965892624, 0.056421094932723785, -0.9964959176468431]
  roll_deg: 118.2715423346325
  standoff: 0.002
target: [0.45313096155426974, -0.0005271676963953162, 0.1667137102402721]
cameras:
  rate_hz: 30.0
  noise_std: 2.326898805227726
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
