# suite_s91357_066: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 6.515778762822571
#   tilt_azimuth_deg: 235.12631000061253
#   roll_deg: 120.85143534707049
#   depth_mm: 70.48712299596579
#   offset_mm: 2.086045889878023
#   offset_angle_deg: 11.199664319101714
#   layers: [[60.35060692837186, 28736.748144045974], [39.64939307162814, 8893.84733256514]]
#   bevel_angle_deg: 18.698433664312248
#   noise_std: 3.531984771685361
#   seed: 1984815809
name: suite_s91357_066
seed: 1984815809
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.06035060692837186, k_t: 28736.748144045974}
  - {thickness: 0.03964939307162814, k_t: 8893.84733256514}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 18.698433664312248,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.06488255692992174, -0.09309803910179189, -0.9935406428131849]
  roll_deg: 120.85143534707049
  standoff: 0.002
target: [0.44747104362757184, -0.006965623040008179, 0.14987246923615555]
cameras:
  rate_hz: 30.0
  noise_std: 3.531984771685361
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
