# suite_s91357_015: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 7.3976247519649005
#   tilt_azimuth_deg: 34.97370298214379
#   roll_deg: 108.75260936414969
#   depth_mm: 62.20398331061092
#   offset_mm: 15.959440493343934
#   offset_angle_deg: 209.60116513047785
#   layers: []
#   bevel_angle_deg: 37.05473309875207
#   noise_std: 2.3741763172325054
#   seed: 821767529
#   world: "continuum"
#   young_pa: 25601.2063288049
#   poisson: 0.4726470210827157
name: suite_s91357_015
seed: 821767529
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 7369.049961705214}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 37.05473309875207,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.10550338433186095, 0.07380212409138291, -0.9916765008681631]
  roll_deg: 108.75260936414969
  standoff: 0.002
target: [0.4427025589797758, 0.012452605547951393, 0.15742429185226245]
cameras:
  rate_hz: 30.0
  noise_std: 2.3741763172325054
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
physics: {model: continuum, young: 25601.2063288049, poisson: 0.4726470210827157,
  max_depth: 0.095}
controller: {}
