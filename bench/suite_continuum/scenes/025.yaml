# suite_s91357_025: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 7.400948809040626
#   tilt_azimuth_deg: 355.0081413479016
#   roll_deg: 112.09415167723284
#   depth_mm: 54.116122657336106
#   offset_mm: 15.546712112035628
#   offset_angle_deg: 252.46649521324616
#   layers: []
#   bevel_angle_deg: 42.02671137890401
#   noise_std: 2.0062619706813987
#   seed: 1731590056
#   world: "continuum"
#   young_pa: 13795.759216869303
#   poisson: 0.4837850741640562
name: suite_s91357_025
seed: 1731590056
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 5104.141338113914}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 42.02671137890401,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.1283234438023988, -0.011208473353447528, -0.9916690294124233]
  roll_deg: 112.09415167723284
  standoff: 0.002
target: [0.4523207621468142, 0.014216936204778558, 0.16556887125030814]
cameras:
  rate_hz: 30.0
  noise_std: 2.0062619706813987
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
  realism: {enabled: true}
physics: {model: continuum, young: 13795.759216869303, poisson: 0.4837850741640562,
  max_depth: 0.095}
controller: {}
