# suite_s91357_020: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 4.258007489189789
#   tilt_azimuth_deg: 338.01764300293115
#   roll_deg: -45.86560106259449
#   depth_mm: 67.53907914534327
#   offset_mm: 0.4502497375846448
#   offset_angle_deg: 295.954129817346
#   layers: []
#   bevel_angle_deg: 44.98302419117395
#   noise_std: 3.687806171472421
#   seed: 1129298116
#   world: "continuum"
#   young_pa: 30975.660342282692
#   poisson: 0.45813471833002184
name: suite_s91357_020
seed: 1129298116
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 29547.229755985147}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 44.98302419117395,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.06884998046180132, -0.02779253918066782, -0.9972398181763004]
  roll_deg: -45.86560106259449
  standoff: 0.002
target: [0.4548474237316452, -0.0014723992171808064, 0.15264968849115645]
cameras:
  rate_hz: 30.0
  noise_std: 3.687806171472421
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
physics: {model: continuum, young: 30975.660342282692, poisson: 0.45813471833002184,
  max_depth: 0.095}
controller: {}
