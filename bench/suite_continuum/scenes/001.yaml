# suite_s91357_001: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 4.8800403534603864
#   tilt_azimuth_deg: 94.74000346437059
#   roll_deg: 162.99544343769963
#   depth_mm: 66.42027006886991
#   offset_mm: 4.3759438047973065
#   offset_angle_deg: 336.02264684225423
#   layers: []
#   bevel_angle_deg: 34.08842654242932
#   noise_std: 1.7593566431402823
#   seed: 562866260
#   world: "continuum"
#   young_pa: 16611.922840377072
#   poisson: 0.45861738934409985
name: suite_s91357_001
seed: 562866260
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 26214.339140253764}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 34.08842654242932,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.0070296886264311536, 0.08477888523035394, -0.9963749917058907]
  roll_deg: 162.99544343769963
  standoff: 0.002
target: [0.4535323770851259, 0.007402910729611204, 0.15394305195467892]
cameras:
  rate_hz: 30.0
  noise_std: 1.7593566431402823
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
physics: {model: continuum, young: 16611.922840377072, poisson: 0.45861738934409985,
  max_depth: 0.095}
controller: {}
