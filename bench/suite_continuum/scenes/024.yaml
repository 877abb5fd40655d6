# suite_s91357_024: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 1.5988148056016707
#   tilt_azimuth_deg: 352.9572553741404
#   roll_deg: 8.292621934558326
#   depth_mm: 63.37106074139044
#   offset_mm: 19.798734260276024
#   offset_angle_deg: 319.541542835467
#   layers: []
#   bevel_angle_deg: 15.836892383584322
#   noise_std: 3.425490146581865
#   seed: 322908863
#   world: "continuum"
#   young_pa: 48100.02822522781
#   poisson: 0.4614852458931116
name: suite_s91357_024
seed: 322908863
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 30723.244883555537}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 15.836892383584322,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.02769044727769801, -0.00342093080437519, -0.9996106924007929]
  roll_deg: 8.292621934558326
  standoff: 0.002
target: [0.46681460812202846, 0.012630466935166916, 0.15702681938713675]
cameras:
  rate_hz: 30.0
  noise_std: 3.425490146581865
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
physics: {model: continuum, young: 48100.02822522781, poisson: 0.4614852458931116,
  max_depth: 0.095}
controller: {}
