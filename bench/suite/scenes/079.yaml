# suite_s91357_079: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 1.7118102443075838
#   tilt_azimuth_deg: 319.2436784179483
#   roll_deg: -109.21154766516162
#   depth_mm: 78.14726311394563
#   offset_mm: 17.126065407143287
#   offset_angle_deg: 38.522932176317426
#   layers: [[22.308970433400603, 22230.355870840074], [77.6910295665994, 45811.29195113304]]
#   bevel_angle_deg: 37.11195391065261
#   noise_std: 2.2462826144903785
#   seed: 1984268202
name: suite_s91357_079
seed: 1984268202
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.022308970433400604, k_t: 22230.355870840074}
  - {thickness: 0.0776910295665994, k_t: 45811.29195113304}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 37.11195391065261,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.022628042061145964, -0.01950191906977089, -0.9995537238513371]
  roll_deg: -109.21154766516162
  standoff: 0.002
target: [0.4651589099287335, -0.012188582995827967, 0.1423988225420751]
cameras:
  rate_hz: 30.0
  noise_std: 2.2462826144903785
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
