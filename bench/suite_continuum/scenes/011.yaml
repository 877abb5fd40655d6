# suite_s91357_011: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 5.170370244157876
#   tilt_azimuth_deg: 206.25418664756023
#   roll_deg: 137.38076795307165
#   depth_mm: 54.36959661216878
#   offset_mm: 12.971272699636735
#   offset_angle_deg: 357.105461931011
#   layers: []
#   bevel_angle_deg: 23.480913165332616
#   noise_std: 3.0518565658679657
#   seed: 861612198
#   world: "continuum"
#   young_pa: 13398.402096000133
#   poisson: 0.47802571287379564
name: suite_s91357_011
seed: 861612198
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 10901.995369553757}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 23.480913165332616,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.08082107010034442, -0.03986388318197582, -0.9959311348911073]
  roll_deg: 137.38076795307165
  standoff: 0.002
target: [0.4585159552990006, -0.0015128840418348276, 0.16477775232354552]
cameras:
  rate_hz: 30.0
  noise_std: 3.0518565658679657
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
physics: {model: continuum, young: 13398.402096000133, poisson: 0.47802571287379564,
  max_depth: 0.095}
controller: {}
