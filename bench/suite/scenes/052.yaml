# suite_s91357_052: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 7.162303787892767
#   tilt_azimuth_deg: 101.07355489867601
#   roll_deg: 132.34371723578397
#   depth_mm: 53.373911724675374
#   offset_mm: 8.875064236663004
#   offset_angle_deg: 316.06139350247855
#   layers: [[33.66769755585314, 8371.527346737803], [66.33230244414686, 5986.48294786889]]
#   bevel_angle_deg: 19.43519472283125
#   noise_std: 2.8139030362934276
#   seed: 1339363797
name: suite_s91357_052
seed: 1339363797
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.03366769755585314, k_t: 8371.527346737803}
  - {thickness: 0.06633230244414687, k_t: 5986.48294786889}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 19.43519472283125,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.023947256749799275, 0.12235909790328801, -0.9921969462029465]
  roll_deg: 132.34371723578397
  standoff: 0.002
target: [0.45512895140414333, 0.012642802971827693, 0.16764167106841724]
cameras:
  rate_hz: 30.0
  noise_std: 2.8139030362934276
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
