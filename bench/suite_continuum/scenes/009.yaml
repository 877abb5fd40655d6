# suite_s91357_009: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 2.6504878885472207
#   tilt_azimuth_deg: 281.066196410714
#   roll_deg: -45.73938188848612
#   depth_mm: 71.72868031071847
#   offset_mm: 1.7891566933794434
#   offset_angle_deg: 326.17477553661473
#   layers: []
#   bevel_angle_deg: 40.586671844331086
#   noise_std: 2.1442547151585125
#   seed: 508360240
#   world: "continuum"
#   young_pa: 11385.58852913682
#   poisson: 0.4605047976319987
name: suite_s91357_009
seed: 508360240
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 32615.019488564332}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 40.586671844331086,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.008876066184774028, -0.0453833999244443, -0.9989302090038029]
  roll_deg: -45.73938188848612
  standoff: 0.002
target: [0.4521233345528114, -0.0022603630994493993, 0.1483160626791036]
cameras:
  rate_hz: 30.0
  noise_std: 2.1442547151585125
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
physics: {model: continuum, young: 11385.58852913682, poisson: 0.4605047976319987,
  max_depth: 0.095}
controller: {}
