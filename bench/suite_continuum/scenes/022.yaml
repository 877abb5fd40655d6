# suite_s91357_022: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 2.798823772443618
#   tilt_azimuth_deg: 312.891760444571
#   roll_deg: 38.63777642758626
#   depth_mm: 65.55102101260219
#   offset_mm: 18.05441243694424
#   offset_angle_deg: 237.35491888068123
#   layers: []
#   bevel_angle_deg: 42.72819533832704
#   noise_std: 2.544318522991652
#   seed: 1113234977
#   world: "continuum"
#   young_pa: 20955.719491137028
#   poisson: 0.4649730330414028
name: suite_s91357_022
seed: 1113234977
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 23535.48859692076}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 42.72819533832704,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.03323395560601472, -0.03577431116999707, -0.9988071399700192]
  roll_deg: 38.63777642758626
  standoff: 0.002
target: [0.4424628381087645, 0.012847551122375544, 0.15365974235035595]
cameras:
  rate_hz: 30.0
  noise_std: 2.544318522991652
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
physics: {model: continuum, young: 20955.719491137028, poisson: 0.4649730330414028,
  max_depth: 0.095}
controller: {}
