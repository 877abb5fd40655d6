# suite_s91357_016: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 5.454925386779705
#   tilt_azimuth_deg: 58.21205796447856
#   roll_deg: 32.89144487580489
#   depth_mm: 61.590758069066865
#   offset_mm: 19.753653707575175
#   offset_angle_deg: 288.0755299163191
#   layers: []
#   bevel_angle_deg: 38.72523635691888
#   noise_std: 3.6717941683696607
#   seed: 1903414997
#   world: "continuum"
#   young_pa: 10395.571927896393
#   poisson: 0.48817021664990445
name: suite_s91357_016
seed: 1903414997
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 9459.852356461106}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 38.72523635691888,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.05007680727125586, 0.08080358731696811, -0.9954712922280715]
  roll_deg: 32.89144487580489
  standoff: 0.002
target: [0.4591292679484226, 0.023694126319934405, 0.16051157121774]
cameras:
  rate_hz: 30.0
  noise_std: 3.6717941683696607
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
physics: {model: continuum, young: 10395.571927896393, poisson: 0.48817021664990445,
  max_depth: 0.095}
controller: {}
