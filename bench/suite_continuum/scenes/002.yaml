# suite_s91357_002: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 4.990043175703818
#   tilt_azimuth_deg: 277.2842857212401
#   roll_deg: -78.60694325337734
#   depth_mm: 82.12065125821582
#   offset_mm: 13.856629800687987
#   offset_angle_deg: 96.53275470872994
#   layers: []
#   bevel_angle_deg: 36.54147358850544
#   noise_std: 2.0464320738801702
#   seed: 950420478
#   world: "continuum"
#   young_pa: 33643.98848078778
#   poisson: 0.4573654790838246
name: suite_s91357_002
seed: 950420478
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 5023.61170975338}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 36.54147358850544,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.011028749576835275, -0.08628060875625967, -0.9962098289192999]
  roll_deg: -78.60694325337734
  standoff: 0.002
target: [0.4493161503898182, -0.020800740586161607, 0.13936087120209767]
cameras:
  rate_hz: 30.0
  noise_std: 2.0464320738801702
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
physics: {model: continuum, young: 33643.98848078778, poisson: 0.4573654790838246,
  max_depth: 0.095}
controller: {}
