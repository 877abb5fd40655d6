# suite_s91357_034: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 7.908404624419973
#   tilt_azimuth_deg: 178.16139384441257
#   roll_deg: -24.356468069495264
#   depth_mm: 61.23345726207467
#   offset_mm: 6.72304207061496
#   offset_angle_deg: 72.77571688761454
#   layers: [[100.0, 21170.763296660916]]
#   bevel_angle_deg: 19.85804408149321
#   noise_std: 1.7536235435646863
#   seed: 1866129811
name: suite_s91357_034
seed: 1866129811
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 21170.763296660916}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 19.85804408149321,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.13751900522692376, 0.004414463263489686, -0.9904892910655282]
  roll_deg: -24.356468069495264
  standoff: 0.002
target: [0.4435472024013836, -0.006151158044138226, 0.1590470653633731]
cameras:
  rate_hz: 30.0
  noise_std: 1.7536235435646863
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
