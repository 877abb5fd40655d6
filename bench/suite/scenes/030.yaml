# suite_s91357_030: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 6.710798731614899
#   tilt_azimuth_deg: 82.26054034668624
#   roll_deg: -170.2440760139196
#   depth_mm: 72.47119025729747
#   offset_mm: 7.7828966780963915
#   offset_angle_deg: 119.23318503038719
#   layers: [[23.963590688569745, 9379.400075741109], [19.028221020620748, 19098.34889504552], [57.00818829080951, 5142.511666757089]]
#   bevel_angle_deg: 22.43021491613483
#   noise_std: 2.917256516041227
#   seed: 1874504970
name: suite_s91357_030
seed: 1874504970
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.023963590688569746, k_t: 9379.400075741109}
  - {thickness: 0.01902822102062075, k_t: 19098.34889504552}
  - {thickness: 0.05700818829080951, k_t: 5142.511666757089}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 22.43021491613483,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.015737097869780076, 0.11579342606737594, -0.9931486425657622]
  roll_deg: -170.2440760139196
  standoff: 0.002
target: [0.4473525276277344, 0.0016457107265148369, 0.14717878451814984]
cameras:
  rate_hz: 30.0
  noise_std: 2.917256516041227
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
