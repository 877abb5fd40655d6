# suite_s91357_003: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 2.5852270249116804
#   tilt_azimuth_deg: 320.5085280368356
#   roll_deg: -50.32928298489654
#   depth_mm: 89.2696477474073
#   offset_mm: 0.3349240711090773
#   offset_angle_deg: 120.98094376089188
#   layers: []
#   bevel_angle_deg: 44.16483042895247
#   noise_std: 1.7622984092073524
#   seed: 10845709
#   world: "continuum"
#   young_pa: 7495.550835253118
#   poisson: 0.4642478632411563
name: suite_s91357_003
seed: 10845709
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 10710.475919666995}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 44.16483042895247,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.03480871703900213, -0.028685391401718902, -0.9989822328441227]
  roll_deg: -50.32928298489654
  standoff: 0.002
target: [0.4529347764848972, -0.0028477599415631977, 0.13082343618764786]
cameras:
  rate_hz: 30.0
  noise_std: 1.7622984092073524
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
physics: {model: continuum, young: 7495.550835253118, poisson: 0.4642478632411563,
  max_depth: 0.095}
controller: {}
