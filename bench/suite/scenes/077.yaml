# suite_s91357_077: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 7.273465705115612
#   tilt_azimuth_deg: 144.90948564241685
#   roll_deg: 85.84670498595625
#   depth_mm: 83.77041238989207
#   offset_mm: 16.637986826462544
#   offset_angle_deg: 183.38705755077962
#   layers: [[73.32081486407841, 42771.944962969865], [26.679185135921585, 7272.8115850932345]]
#   bevel_angle_deg: 29.47017531459863
#   noise_std: 2.410127616952257
#   seed: 1724473443
name: suite_s91357_077
seed: 1724473443
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.07332081486407842, k_t: 42771.944962969865}
  - {thickness: 0.026679185135921588, k_t: 7272.8115850932345}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 29.47017531459863,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.10359409047126898, 0.07278152716519021, -0.9919531812151888]
  roll_deg: 85.84670498595625
  standoff: 0.002
target: [0.42481022677797026, 0.00707731849810697, 0.13869999086402762]
cameras:
  rate_hz: 30.0
  noise_std: 2.410127616952257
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
