# suite_s91357_068: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 6.24149665521226
#   tilt_azimuth_deg: 206.64741450164527
#   roll_deg: 72.62838199326293
#   depth_mm: 86.58742663158729
#   offset_mm: 14.980940530775735
#   offset_angle_deg: 71.73343577511635
#   layers: [[100.0, 29677.133561052557]]
#   bevel_angle_deg: 25.252770294771995
#   noise_std: 1.40962042753018
#   seed: 1873209961
name: suite_s91357_068
seed: 1873209961
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 29677.133561052557}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 25.252770294771995,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.09717154446851364, -0.048760504423307705, -0.99407248435614]
  roll_deg: 72.62838199326293
  standoff: 0.002
target: [0.44632697810472977, -0.01843115395209553, 0.13415937730876967]
cameras:
  rate_hz: 30.0
  noise_std: 1.40962042753018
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
