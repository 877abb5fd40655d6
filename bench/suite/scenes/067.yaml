# suite_s91357_067: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 6.123703538494711
#   tilt_azimuth_deg: 198.8552302123749
#   roll_deg: 169.80111925130655
#   depth_mm: 62.631478057806085
#   offset_mm: 19.23296438153939
#   offset_angle_deg: 253.16095466154576
#   layers: [[69.39555328008564, 15289.743554306147], [6.173010338653896, 31683.37858664163], [24.43143638126047, 24131.7882510543]]
#   bevel_angle_deg: 24.15575039557242
#   noise_std: 1.9178914327851067
#   seed: 135502312
name: suite_s91357_067
seed: 135502312
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.06939555328008563, k_t: 15289.743554306147}
  - {thickness: 0.006173010338653896, k_t: 31683.37858664163}
  - {thickness: 0.02443143638126047, k_t: 24131.7882510543}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 24.15575039557242,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.10095102638377214, -0.034475157521761335, -0.9942938970877336]
  roll_deg: 169.80111925130655
  standoff: 0.002
target: [0.4380701956634395, 0.016238126482769375, 0.15765730211622234]
cameras:
  rate_hz: 30.0
  noise_std: 1.9178914327851067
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
