# suite_s91357_063: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 1.2043877082863892
#   tilt_azimuth_deg: 125.62876107452487
#   roll_deg: -174.8608705393756
#   depth_mm: 58.350183443463
#   offset_mm: 10.632000922642513
#   offset_angle_deg: 106.38676428487018
#   layers: [[100.0, 6463.276688860975]]
#   bevel_angle_deg: 38.15163257039809
#   noise_std: 1.3593402654659525
#   seed: 609554973
name: suite_s91357_063
seed: 609554973
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 6463.276688860975}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 38.15163257039809,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.01224421029873729, 0.017084406919561135, -0.9997790767736476]
  roll_deg: -174.8608705393756
  standoff: 0.002
target: [0.4462841405636283, -0.009201753262662659, 0.16152518937998123]
cameras:
  rate_hz: 30.0
  noise_std: 1.3593402654659525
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
