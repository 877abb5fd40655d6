# suite_s91357_029: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 3.7316046476610225
#   tilt_azimuth_deg: 124.02127738350055
#   roll_deg: -47.41542904977263
#   depth_mm: 83.3745720718858
#   offset_mm: 16.88782701589635
#   offset_angle_deg: 181.39632303239563
#   layers: []
#   bevel_angle_deg: 28.82868381356264
#   noise_std: 2.006955283233234
#   seed: 49100664
#   world: "continuum"
#   young_pa: 32938.05143321669
#   poisson: 0.4744864927128033
name: suite_s91357_029
seed: 49100664
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 12027.039080386481}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 28.82868381356264,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.036413848699808814, 0.05394252929433274, -0.9978798701027081]
  roll_deg: -47.41542904977263
  standoff: 0.002
target: [0.43009323762720897, 0.004908359077620132, 0.1374400412276793]
cameras:
  rate_hz: 30.0
  noise_std: 2.006955283233234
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
physics: {model: continuum, young: 32938.05143321669, poisson: 0.4744864927128033,
  max_depth: 0.095}
controller: {}
