# suite_s91357_092: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 4.698401189122715
#   tilt_azimuth_deg: 319.2347010351595
#   roll_deg: 32.15322320378854
#   depth_mm: 87.22993805306388
#   offset_mm: 7.69761258227218
#   offset_angle_deg: 14.813154810967287
#   layers: [[100.0, 39927.28040767394]]
#   bevel_angle_deg: 29.384746335892544
#   noise_std: 3.9653674796612624
#   seed: 1141544255
name: suite_s91357_092
seed: 1141544255
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 39927.28040767394}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 29.384746335892544,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.06203839749259971, -0.05348457412830609, -0.9966396728842696]
  roll_deg: 32.15322320378854
  standoff: 0.002
target: [0.4628324705265021, -0.006630670323475121, 0.13363057691835636]
cameras:
  rate_hz: 30.0
  noise_std: 3.9653674796612624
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
