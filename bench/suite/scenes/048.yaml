# suite_s91357_048: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 1.45469526402354
#   tilt_azimuth_deg: 317.1945774878548
#   roll_deg: 171.47522303051858
#   depth_mm: 79.26418171861548
#   offset_mm: 5.846489820095266
#   offset_angle_deg: 212.8906241441358
#   layers: [[88.8372426602481, 5326.456510000721], [11.162757339751906, 46702.17058855562]]
#   bevel_angle_deg: 28.432666489617496
#   noise_std: 1.8270395208680306
#   seed: 795796977
name: suite_s91357_048
seed: 795796977
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.0888372426602481, k_t: 5326.456510000721}
  - {thickness: 0.011162757339751906, k_t: 46702.17058855562}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 28.432666489617496,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.018625196558281716, -0.01725039561476405, -0.9996777110170555]
  roll_deg: 171.47522303051858
  standoff: 0.002
target: [0.4465688344332735, 0.0018070496618002704, 0.14061515496575136]
cameras:
  rate_hz: 30.0
  noise_std: 1.8270395208680306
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
