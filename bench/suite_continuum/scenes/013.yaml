# suite_s91357_013: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 7.370087002386269
#   tilt_azimuth_deg: 3.4370735789645757
#   roll_deg: 18.991932264301596
#   depth_mm: 87.74145288358666
#   offset_mm: 18.651772393226118
#   offset_angle_deg: 104.10099891078481
#   layers: []
#   bevel_angle_deg: 21.72808718683899
#   noise_std: 2.7469846346683857
#   seed: 765665411
#   world: "continuum"
#   young_pa: 46486.10638226899
#   poisson: 0.46390169810569926
name: suite_s91357_013
seed: 765665411
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 8491.28427247617}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 21.72808718683899,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.1280471065781113, 0.007690549175139181, -0.9917382688745849]
  roll_deg: 18.991932264301596
  standoff: 0.002
target: [0.45674609590219645, -0.017414437936982878, 0.13226358390640344]
cameras:
  rate_hz: 30.0
  noise_std: 2.7469846346683857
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
physics: {model: continuum, young: 46486.10638226899, poisson: 0.46390169810569926,
  max_depth: 0.095}
controller: {}
