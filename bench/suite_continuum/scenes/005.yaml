# suite_s91357_005: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 7.911853447326051
#   tilt_azimuth_deg: 341.28148318954607
#   roll_deg: -77.12137911360199
#   depth_mm: 78.12808547487336
#   offset_mm: 18.35295798747518
#   offset_angle_deg: 17.276530544169546
#   layers: []
#   bevel_angle_deg: 40.15873277430062
#   noise_std: 1.399736956182778
#   seed: 863900163
#   world: "continuum"
#   young_pa: 13302.244270862937
#   poisson: 0.4862228700958568
name: suite_s91357_005
seed: 863900163
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.09999999999999999, k_t: 13242.105417941188}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 40.15873277430062,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.13036871510176015, -0.044174340236510755, -0.9904810072825148]
  roll_deg: -77.12137911360199
  standoff: 0.002
target: [0.47752909836462387, -0.008896466509008574, 0.14514126347750653]
cameras:
  rate_hz: 30.0
  noise_std: 1.399736956182778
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
physics: {model: continuum, young: 13302.244270862937, poisson: 0.4862228700958568,
  max_depth: 0.095}
controller: {}
