# suite_s91357_006: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 3.9987902752285844
#   tilt_azimuth_deg: 3.64589641743418
#   roll_deg: 105.26651875824359
#   depth_mm: 59.38784806429441
#   offset_mm: 5.214820835776262
#   offset_angle_deg: 62.36292407768716
#   layers: []
#   bevel_angle_deg: 27.852137140846317
#   noise_std: 2.3115198242850408
#   seed: 1094077679
#   world: "continuum"
#   young_pa: 11544.60870986423
#   poisson: 0.4728461331948198
name: suite_s91357_006
seed: 1094077679
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 10908.308077283104}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 27.852137140846317,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.06959427469825293, 0.004434472181482819, -0.9975655228533591]
  roll_deg: 105.26651875824359
  standoff: 0.002
target: [0.45654761050593595, -0.004356429348546189, 0.16090464337995206]
cameras:
  rate_hz: 30.0
  noise_std: 2.3115198242850408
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
physics: {model: continuum, young: 11544.60870986423, poisson: 0.4728461331948198,
  max_depth: 0.095}
controller: {}
