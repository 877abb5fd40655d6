# suite_s91357_099: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 3.7902096524260287
#   tilt_azimuth_deg: 27.972909793193978
#   roll_deg: -15.379678721642506
#   depth_mm: 74.63434668681766
#   offset_mm: 6.129201946725608
#   offset_angle_deg: 272.31204017823734
#   layers: [[100.0, 11934.822513132289]]
#   bevel_angle_deg: 22.832639879733655
#   noise_std: 2.1075444372690155
#   seed: 1225815592
name: suite_s91357_099
seed: 1225815592
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 11934.822513132289}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 22.832639879733655,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.05838050566798245, 0.031006067502981315, -0.9978127781983709]
  roll_deg: -15.379678721642506
  standoff: 0.002
target: [0.45459294050093846, 0.008435385454364798, 0.1457329010148978]
cameras:
  rate_hz: 30.0
  noise_std: 2.1075444372690155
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
