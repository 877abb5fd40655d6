# suite_s91357_010: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 3.6051230381106736
#   tilt_azimuth_deg: 195.38530701499937
#   roll_deg: 134.0044196883277
#   depth_mm: 54.34816060821585
#   offset_mm: 7.195526834136685
#   offset_angle_deg: 97.43345352995328
#   layers: []
#   bevel_angle_deg: 43.973456239766705
#   noise_std: 1.9251142891093844
#   seed: 724984495
#   world: "continuum"
#   young_pa: 15023.853043331095
#   poisson: 0.4719043652308939
name: suite_s91357_010
seed: 724984495
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 5901.179470436334}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 43.973456239766705,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.06062636456062145, -0.01668255752915467, -0.9980211100945957]
  roll_deg: 134.0044196883277
  standoff: 0.002
target: [0.44578308058924065, -0.008040727513094358, 0.16593464640215017]
cameras:
  rate_hz: 30.0
  noise_std: 1.9251142891093844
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
physics: {model: continuum, young: 15023.853043331095, poisson: 0.4719043652308939,
  max_depth: 0.095}
controller: {}
