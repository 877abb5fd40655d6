# suite_s91357_035: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 5.644956014174188
#   tilt_azimuth_deg: 63.905591405154276
#   roll_deg: -93.28429653482898
#   depth_mm: 66.52017516452895
#   offset_mm: 1.83479886512103
#   offset_angle_deg: 345.1897807339003
#   layers: [[13.048215137893276, 44257.536305815185], [56.646724897524834, 12200.920489770371], [30.305059964581886, 14149.45803677314]]
#   bevel_angle_deg: 29.663051222704638
#   noise_std: 1.989361559606738
#   seed: 1444392655
name: suite_s91357_035
seed: 1444392655
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.013048215137893277, k_t: 44257.536305815185}
  - {thickness: 0.056646724897524835, k_t: 12200.920489770371}
  - {thickness: 0.030305059964581885, k_t: 14149.45803677314}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 29.663051222704638,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.04326544836509161, 0.08833758741383373, -0.9951505271202297]
  roll_deg: -93.28429653482898
  standoff: 0.002
target: [0.45464839439374605, 0.006343406222136705, 0.15392085186795904]
cameras:
  rate_hz: 30.0
  noise_std: 1.989361559606738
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
