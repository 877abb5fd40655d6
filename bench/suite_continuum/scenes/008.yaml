# suite_s91357_008: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 0.4307651945258488
#   tilt_azimuth_deg: 91.36023716908689
#   roll_deg: 19.521240298001857
#   depth_mm: 89.18387475823359
#   offset_mm: 10.758069182825203
#   offset_angle_deg: 16.830313563067417
#   layers: []
#   bevel_angle_deg: 32.45626290300289
#   noise_std: 2.582458698990994
#   seed: 632623380
#   world: "continuum"
#   young_pa: 17964.329555283675
#   poisson: 0.47603017296219935
name: suite_s91357_008
seed: 632623380
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 5047.105628078227}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 32.45626290300289,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.00017846994526532923, 0.00751608152721277, -0.9999717379341053]
  roll_deg: 19.521240298001857
  standoff: 0.002
target: [0.4602813418519328, -0.002444471234668734, 0.13079339632324677]
cameras:
  rate_hz: 30.0
  noise_std: 2.582458698990994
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
physics: {model: continuum, young: 17964.329555283675, poisson: 0.47603017296219935,
  max_depth: 0.095}
controller: {}
