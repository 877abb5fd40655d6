# suite_s91357_056: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 0.5415844785104751
#   tilt_azimuth_deg: 247.69336547067044
#   roll_deg: 179.40929185187025
#   depth_mm: 52.795384024311545
#   offset_mm: 10.13776760731478
#   offset_angle_deg: 102.27040708351251
#   layers: [[40.84438681302953, 5007.2677820850895], [30.236800016351665, 31565.820453032], [28.918813170618805, 15592.891092642836]]
#   bevel_angle_deg: 21.5027193919397
#   noise_std: 2.4436994055670986
#   seed: 1290761189
name: suite_s91357_056
seed: 1290761189
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.04084438681302953, k_t: 5007.2677820850895}
  - {thickness: 0.030236800016351668, k_t: 31565.820453032}
  - {thickness: 0.028918813170618805, k_t: 15592.891092642836}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 21.5027193919397,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.003587742895817307, -0.008744936638131442, -0.9999553260941754]
  roll_deg: 179.40929185187025
  standoff: 0.002
target: [0.44765637205897846, -0.010367488600207827, 0.16730133308580686]
cameras:
  rate_hz: 30.0
  noise_std: 2.4436994055670986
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
