# suite_s91357_084: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 3.9953158051487216
#   tilt_azimuth_deg: 287.13182911693724
#   roll_deg: -175.386352710234
#   depth_mm: 59.729251922005034
#   offset_mm: 3.3596651849269787
#   offset_angle_deg: 201.6508315413773
#   layers: [[100.0, 11991.48896626377]]
#   bevel_angle_deg: 20.832038989088616
#   noise_std: 2.7319752953525236
#   seed: 2023316124
name: suite_s91357_084
seed: 2023316124
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 11991.48896626377}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 20.832038989088616,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.020524227333012183, -0.06658340856418471, -0.9975697498402594]
  roll_deg: -175.386352710234
  standoff: 0.002
target: [0.4481056159168263, -0.002740181840139854, 0.16026915706483344]
cameras:
  rate_hz: 30.0
  noise_std: 2.7319752953525236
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
