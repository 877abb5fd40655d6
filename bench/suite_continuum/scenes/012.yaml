# suite_s91357_012: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 6.184638664941869
#   tilt_azimuth_deg: 27.97655037533277
#   roll_deg: -103.35618616455102
#   depth_mm: 52.99401358332238
#   offset_mm: 18.49385043783778
#   offset_angle_deg: 332.81464681863605
#   layers: []
#   bevel_angle_deg: 23.739608818294094
#   noise_std: 2.594255472819364
#   seed: 1083600806
#   world: "continuum"
#   young_pa: 7797.451911499285
#   poisson: 0.4748714663653265
name: suite_s91357_012
seed: 1083600806
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 8630.03413811753}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 23.739608818294094,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.09514312093703227, 0.050538557313737555, -0.9941798835034872]
  roll_deg: -103.35618616455102
  standoff: 0.002
target: [0.47137741085255297, 0.011116739274531771, 0.16930668295692514]
cameras:
  rate_hz: 30.0
  noise_std: 2.594255472819364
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
physics: {model: continuum, young: 7797.451911499285, poisson: 0.4748714663653265,
  max_depth: 0.095}
controller: {}
