# suite_s91357_028: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 0.47521172274741286
#   tilt_azimuth_deg: 126.66892074908614
#   roll_deg: 132.57463496764245
#   depth_mm: 63.92281154283156
#   offset_mm: 19.640090308725497
#   offset_angle_deg: 275.900795567357
#   layers: []
#   bevel_angle_deg: 23.41383119933316
#   noise_std: 3.7260631114000224
#   seed: 1784895015
#   world: "continuum"
#   young_pa: 19852.696985960996
#   poisson: 0.48824260522069574
name: suite_s91357_028
seed: 1784895015
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 32571.73414455187}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 23.41383119933316,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.004953043795155824, 0.0066525460167915496, -0.9999656049028175]
  roll_deg: 132.57463496764245
  standoff: 0.002
target: [0.4517031324483064, 0.019960842268064195, 0.15619934875968552]
cameras:
  rate_hz: 30.0
  noise_std: 3.7260631114000224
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
physics: {model: continuum, young: 19852.696985960996, poisson: 0.48824260522069574,
  max_depth: 0.095}
controller: {}
