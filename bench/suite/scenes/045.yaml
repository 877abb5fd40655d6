# suite_s91357_045: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 0.18926639907303056
#   tilt_azimuth_deg: 268.28699242360085
#   roll_deg: -64.48734590974853
#   depth_mm: 82.57986554811163
#   offset_mm: 5.3973722928713785
#   offset_angle_deg: 219.7813198256049
#   layers: [[100.0, 7784.999410934139]]
#   bevel_angle_deg: 24.066493484814472
#   noise_std: 3.8402304436818957
#   seed: 1117586632
name: suite_s91357_045
seed: 1117586632
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 7784.999410934139}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 24.066493484814472,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-9.874657617905073e-05, -0.0033018395657293644, -0.9999945440374142]
  roll_deg: -64.48734590974853
  standoff: 0.002
target: [0.44584400602599483, 0.003180873924902553, 0.13740959149650633]
cameras:
  rate_hz: 30.0
  noise_std: 3.8402304436818957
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
