# suite_s91357_065: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 3.5303614804423518
#   tilt_azimuth_deg: 317.29044180874934
#   roll_deg: -76.1436253817965
#   depth_mm: 68.60981826068219
#   offset_mm: 1.5860071097007045
#   offset_angle_deg: 355.79729700892034
#   layers: [[33.62720430050396, 28326.850533072884], [66.37279569949604, 7138.7201517565645]]
#   bevel_angle_deg: 26.686740056497342
#   noise_std: 1.2096726088764598
#   seed: 1063500082
name: suite_s91357_065
seed: 1063500082
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.03362720430050396, k_t: 28326.850533072884}
  - {thickness: 0.06637279569949604, k_t: 7138.7201517565645}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 26.686740056497342,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.04524719999386877, -0.04176689220838603, -0.9981023081868752]
  roll_deg: -76.1436253817965
  standoff: 0.002
target: [0.45468474156763333, -0.002749489386950476, 0.15158716432663097]
cameras:
  rate_hz: 30.0
  noise_std: 1.2096726088764598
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
