# suite_s91357_081: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 0.8578475471486726
#   tilt_azimuth_deg: 313.46029524992286
#   roll_deg: 136.43641305781085
#   depth_mm: 66.45918634201806
#   offset_mm: 17.05116834538319
#   offset_angle_deg: 77.18879244463335
#   layers: [[55.888839353959554, 10054.293703923067], [44.111160646040446, 25960.554235970943]]
#   bevel_angle_deg: 17.15901506876085
#   noise_std: 2.5957456763983373
#   seed: 738274091
name: suite_s91357_081
seed: 738274091
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.05588883935395955, k_t: 10054.293703923067}
  - {thickness: 0.04411116064604045, k_t: 25960.554235970943}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 17.15901506876085,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.010298313219367668, -0.010867230070941572, -0.9998879177464948]
  roll_deg: 136.43641305781085
  standoff: 0.002
target: [0.454463269252177, -0.017347942001000375, 0.15376787843426595]
cameras:
  rate_hz: 30.0
  noise_std: 2.5957456763983373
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
physics: {spacing: 0.0005, cut_rule: sharp_edge, max_depth: 0.095}
controller: {}
