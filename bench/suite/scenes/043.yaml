# suite_s91357_043: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 1.9920074283569997
#   tilt_azimuth_deg: 335.02536851369024
#   roll_deg: 55.43819461559275
#   depth_mm: 78.04753647983941
#   offset_mm: 16.952722864502476
#   offset_angle_deg: 123.97588655373765
#   layers: [[61.44423750198039, 12542.663126112258], [16.434645810970117, 6136.708308828743], [22.121116687049494, 5388.116222623638]]
#   bevel_angle_deg: 16.36925348073411
#   noise_std: 1.939622704955835
#   seed: 1524109525
name: suite_s91357_043
seed: 1524109525
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.061444237501980394, k_t: 12542.663126112258}
  - {thickness: 0.01643464581097012, k_t: 6136.708308828743}
  - {thickness: 0.022121116687049493, k_t: 5388.116222623638}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 16.36925348073411,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.031509836621951476, -0.014676296567681414, -0.9993956856596468]
  roll_deg: 55.43819461559275
  standoff: 0.002
target: [0.4429835419613597, -0.015202367305684823, 0.1419072979851028]
cameras:
  rate_hz: 30.0
  noise_std: 1.939622704955835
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
