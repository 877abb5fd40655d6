# suite_s91357_019: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 4.6368906129157645
#   tilt_azimuth_deg: 196.05959561316328
#   roll_deg: 175.1967798043654
#   depth_mm: 67.23198745940837
#   offset_mm: 14.566151755034145
#   offset_angle_deg: 283.4431145683984
#   layers: []
#   bevel_angle_deg: 23.45186358320968
#   noise_std: 1.4121635149319984
#   seed: 400853429
#   world: "continuum"
#   young_pa: 40441.08602012822
#   poisson: 0.46583008724723385
name: suite_s91357_019
seed: 400853429
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 15954.863842953657}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 23.45186358320968,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.07768584571456391, -0.022363531999694125, -0.9967270347553093]
  roll_deg: 175.1967798043654
  standoff: 0.002
target: [0.44812850484388095, 0.0126599690745826, 0.15240905679305872]
cameras:
  rate_hz: 30.0
  noise_std: 1.4121635149319984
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
physics: {model: continuum, young: 40441.08602012822, poisson: 0.46583008724723385,
  max_depth: 0.095}
controller: {}
