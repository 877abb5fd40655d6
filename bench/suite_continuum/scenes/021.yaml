# suite_s91357_021: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 0.3659622783364149
#   tilt_azimuth_deg: 77.47998137528407
#   roll_deg: -157.43445720721377
#   depth_mm: 72.80783343809736
#   offset_mm: 7.689708363100031
#   offset_angle_deg: 164.7472340291917
#   layers: []
#   bevel_angle_deg: 24.782166298870408
#   noise_std: 1.8993147526577983
#   seed: 1176956945
#   world: "continuum"
#   young_pa: 26384.543445050986
#   poisson: 0.47696496092748153
name: suite_s91357_021
seed: 1176956945
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 36242.276341751494}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 24.782166298870408,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.0013846224566511208, 0.0062353176505296, -0.9999796016091775]
  roll_deg: -157.43445720721377
  standoff: 0.002
target: [0.4426820004382686, -0.0015689721829759639, 0.1471707652562324]
cameras:
  rate_hz: 30.0
  noise_std: 1.8993147526577983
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
physics: {model: continuum, young: 26384.543445050986, poisson: 0.47696496092748153,
  max_depth: 0.095}
controller: {}
