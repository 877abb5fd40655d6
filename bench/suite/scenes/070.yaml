# suite_s91357_070: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 1.3900610976004968
#   tilt_azimuth_deg: 76.90218155167817
#   roll_deg: 50.5330544545545
#   depth_mm: 67.11376031154941
#   offset_mm: 8.601579373041378
#   offset_angle_deg: 11.174266279637163
#   layers: [[100.0, 12423.596497567842]]
#   bevel_angle_deg: 35.66334824633117
#   noise_std: 2.6875350118321744
#   seed: 1065809107
name: suite_s91357_070
seed: 1065809107
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 12423.596497567842}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 35.66334824633117,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.0054973807246142085, 0.023627661485903513, -0.9997057129064914]
  roll_deg: 50.5330544545545
  standoff: 0.002
target: [0.4588075520519681, -8.07257282828633e-05, 0.15291300795925114]
cameras:
  rate_hz: 30.0
  noise_std: 2.6875350118321744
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
