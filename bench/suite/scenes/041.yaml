# suite_s91357_041: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 6.873184011397695
#   tilt_azimuth_deg: 5.85436826918305
#   roll_deg: 5.417392653894353
#   depth_mm: 85.00370699867246
#   offset_mm: 10.582036917238156
#   offset_angle_deg: 69.42352697707778
#   layers: [[27.320865063015965, 37778.87682209623], [72.67913493698404, 6862.744216664483]]
#   bevel_angle_deg: 17.647990500276475
#   noise_std: 2.260912540777235
#   seed: 483031616
name: suite_s91357_041
seed: 483031616
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.027320865063015967, k_t: 37778.87682209623}
  - {thickness: 0.07267913493698404, k_t: 6862.744216664483}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 17.647990500276475,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.11904802207759095, 0.012206598989822692, -0.9928134605153756]
  roll_deg: 5.417392653894353
  standoff: 0.002
target: [0.4638266017704062, -0.008868600297590528, 0.1359298940105454]
cameras:
  rate_hz: 30.0
  noise_std: 2.260912540777235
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
