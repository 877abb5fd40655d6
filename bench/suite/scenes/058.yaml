# suite_s91357_058: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 0.9467612866383561
#   tilt_azimuth_deg: 332.48339070505716
#   roll_deg: 15.049165277758505
#   depth_mm: 51.688122687208384
#   offset_mm: 15.034689767422844
#   offset_angle_deg: 130.99570978305616
#   layers: [[70.41906033681289, 11470.46093094374], [29.58093966318711, 9477.243954300022]]
#   bevel_angle_deg: 15.251381534140503
#   noise_std: 1.2030320233244671
#   seed: 2103775430
name: suite_s91357_058
seed: 2103775430
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.07041906033681289, k_t: 11470.46093094374}
  - {thickness: 0.02958093966318711, k_t: 9477.243954300022}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 15.251381534140503,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.014654177854931455, -0.00763388219356336, -0.999863480138189]
  roll_deg: 15.049165277758505
  standoff: 0.002
target: [0.4408944422746097, -0.011741813333732528, 0.16826101507107122]
cameras:
  rate_hz: 30.0
  noise_std: 1.2030320233244671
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
