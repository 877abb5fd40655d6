# suite_s91357_014: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 0.677204574710701
#   tilt_azimuth_deg: 340.9073866817657
#   roll_deg: -140.78183434973548
#   depth_mm: 62.98515539744827
#   offset_mm: 2.4700785746808585
#   offset_angle_deg: 318.1239588555893
#   layers: []
#   bevel_angle_deg: 26.088862686825372
#   noise_std: 2.5025464337847882
#   seed: 1114648829
#   world: "continuum"
#   young_pa: 12756.399875157196
#   poisson: 0.4846386187137111
name: suite_s91357_014
seed: 1114648829
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 24697.36376181636}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 26.088862686825372,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.01116901444577161, -0.003866005498281077, -0.9999301511194656]
  roll_deg: -140.78183434973548
  standoff: 0.002
target: [0.4525426362245147, 0.0014053166715259676, 0.15703341223562833]
cameras:
  rate_hz: 30.0
  noise_std: 2.5025464337847882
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
physics: {model: continuum, young: 12756.399875157196, poisson: 0.4846386187137111,
  max_depth: 0.095}
controller: {}
