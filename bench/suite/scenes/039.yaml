# suite_s91357_039: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 4.9168981348972345
#   tilt_azimuth_deg: 134.67745071836396
#   roll_deg: -157.65722956258406
#   depth_mm: 63.10456734633833
#   offset_mm: 4.068150141043176
#   offset_angle_deg: 184.98524410502435
#   layers: [[28.39926214513103, 32757.821252775055], [24.429694592995926, 6416.346014613354], [47.171043261873045, 15060.758563374839]]
#   bevel_angle_deg: 34.45985831741663
#   noise_std: 1.0300534831916834
#   seed: 1660298273
name: suite_s91357_039
seed: 1660298273
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.02839926214513103, k_t: 32757.821252775055}
  - {thickness: 0.024429694592995925, k_t: 6416.346014613354}
  - {thickness: 0.04717104326187305, k_t: 15060.758563374839}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 34.45985831741663,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.0602645197919899, 0.06094689233775974, -0.9963200610088158]
  roll_deg: -157.65722956258406
  standoff: 0.002
target: [0.44215296725799064, 0.004198888999158653, 0.1573938527470569]
cameras:
  rate_hz: 30.0
  noise_std: 1.0300534831916834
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
