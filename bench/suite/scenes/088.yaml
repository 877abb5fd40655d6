# suite_s91357_088: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 1.8185396009173065
#   tilt_azimuth_deg: 234.16078992960087
#   roll_deg: -157.16627775449342
#   depth_mm: 56.95330505374475
#   offset_mm: 18.199818708177105
#   offset_angle_deg: 223.2296588497556
#   layers: [[47.660970913060765, 39441.52255734151], [52.339029086939235, 26956.247282790788]]
#   bevel_angle_deg: 17.143833534330973
#   noise_std: 1.1522402237611984
#   seed: 967498310
name: suite_s91357_088
seed: 967498310
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.04766097091306077, k_t: 39441.52255734151}
  - {thickness: 0.052339029086939236, k_t: 26956.247282790788}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 17.143833534330973,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.018580758753073627, -0.025725731417363826, -0.9994963442390381]
  roll_deg: -157.16627775449342
  standoff: 0.002
target: [0.43567744870745073, 0.010996208168249632, 0.16300122555748908]
cameras:
  rate_hz: 30.0
  noise_std: 1.1522402237611984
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
