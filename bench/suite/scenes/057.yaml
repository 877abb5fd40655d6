# suite_s91357_057: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 4.176709628174276
#   tilt_azimuth_deg: 77.12980408731087
#   roll_deg: -13.336809759721916
#   depth_mm: 81.20574825677048
#   offset_mm: 17.234030426235737
#   offset_angle_deg: 163.58697402073824
#   layers: [[27.477810610121146, 46109.33095764077], [57.67382040847786, 20099.60771513844], [14.848368981400995, 10246.702256479964]]
#   bevel_angle_deg: 30.76824977222649
#   noise_std: 2.056701597141997
#   seed: 824908780
name: suite_s91357_057
seed: 824908780
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.027477810610121146, k_t: 46109.33095764077}
  - {thickness: 0.05767382040847786, k_t: 20099.60771513844}
  - {thickness: 0.014848368981400996, k_t: 10246.702256479964}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 30.76824977222649,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.016222996489636047, 0.07100302491923044, -0.9973441656906689]
  roll_deg: -13.336809759721916
  standoff: 0.002
target: [0.4347934710785826, 0.0009085044378150222, 0.13839533437037457]
cameras:
  rate_hz: 30.0
  noise_std: 2.056701597141997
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
