# suite_s91357_018: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 6.491372650512978
#   tilt_azimuth_deg: 190.45713686339474
#   roll_deg: 2.56460558308126
#   depth_mm: 52.86384195734138
#   offset_mm: 7.6723049595089465
#   offset_angle_deg: 267.3084144348854
#   layers: []
#   bevel_angle_deg: 37.58575868824424
#   noise_std: 1.287172679269247
#   seed: 914084260
#   world: "continuum"
#   young_pa: 8796.837635152724
#   poisson: 0.4823386381830375
name: suite_s91357_018
seed: 914084260
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 19207.90034837382}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 37.58575868824424,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.11117589328545906, -0.020519217816660905, -0.9935888900608605]
  roll_deg: 2.56460558308126
  standoff: 0.002
target: [0.4437472733077729, 0.006577502493451579, 0.1673588571577001]
cameras:
  rate_hz: 30.0
  noise_std: 1.287172679269247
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
physics: {model: continuum, young: 8796.837635152724, poisson: 0.4823386381830375,
  max_depth: 0.095}
controller: {}
