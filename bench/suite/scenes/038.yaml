# suite_s91357_038: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 4.431596356263254
#   tilt_azimuth_deg: 113.46912457418408
#   roll_deg: -118.4730152483288
#   depth_mm: 66.53628009914003
#   offset_mm: 10.011191236436613
#   offset_angle_deg: 251.22766024190437
#   layers: [[44.33299571678934, 5089.821163839837], [55.66700428321066, 10519.024134044399]]
#   bevel_angle_deg: 42.4985054766605
#   noise_std: 1.01010728881351
#   seed: 1761157630
name: suite_s91357_038
seed: 1761157630
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.04433299571678934, k_t: 5089.821163839837}
  - {thickness: 0.05566700428321066, k_t: 10519.024134044399}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 42.4985054766605,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.030772693177265335, 0.07087677180051584, -0.9970102931132434]
  roll_deg: -118.4730152483288
  standoff: 0.002
target: [0.444753070688294, 0.014170681894884182, 0.15443352970583452]
cameras:
  rate_hz: 30.0
  noise_std: 1.01010728881351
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
