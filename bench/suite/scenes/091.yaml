# suite_s91357_091: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 7.250491662095081
#   tilt_azimuth_deg: 84.14139031034743
#   roll_deg: -173.2270047955899
#   depth_mm: 72.03456158437473
#   offset_mm: 18.57272495260307
#   offset_angle_deg: 219.77461053861427
#   layers: [[100.0, 8619.129235345752]]
#   bevel_angle_deg: 32.62050755643664
#   noise_std: 3.607631600684981
#   seed: 174204715
name: suite_s91357_091
seed: 174204715
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 8619.129235345752}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 32.62050755643664,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.012882494846627119, 0.12554827657206497, -0.9920038667143949]
  roll_deg: -173.2270047955899
  standoff: 0.002
target: [0.43663543167422364, 0.020832053986947797, 0.1498477511766824]
cameras:
  rate_hz: 30.0
  noise_std: 3.607631600684981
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
