# suite_s91357_026: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 7.745386281077707
#   tilt_azimuth_deg: 345.5729428080078
#   roll_deg: 84.36047953945126
#   depth_mm: 84.75650725163662
#   offset_mm: 15.680871547744522
#   offset_angle_deg: 238.55161893188355
#   layers: []
#   bevel_angle_deg: 29.071410156229867
#   noise_std: 2.5304106121983234
#   seed: 30314915
#   world: "continuum"
#   young_pa: 10016.828726962058
#   poisson: 0.47800860000491685
name: suite_s91357_026
seed: 30314915
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.09999999999999999, k_t: 36691.67038686192}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 29.071410156229867,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.13052121539959183, -0.03357786049156387, -0.9908767529897058]
  roll_deg: 84.36047953945126
  standoff: 0.002
target: [0.4530100650531963, 0.010524031220880335, 0.13450298526129081]
cameras:
  rate_hz: 30.0
  noise_std: 2.5304106121983234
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
physics: {model: continuum, young: 10016.828726962058, poisson: 0.47800860000491685,
  max_depth: 0.095}
controller: {}
