# suite_s91357_083: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 4.2104063232460645
#   tilt_azimuth_deg: 28.320533201129447
#   roll_deg: 93.1663200694054
#   depth_mm: 65.6746264633224
#   offset_mm: 12.989103389546475
#   offset_angle_deg: 285.47328324392487
#   layers: [[5.323672957307839, 19525.461135745732], [81.24164131362899, 5115.609259771494], [13.434685729063176, 45922.39905624819]]
#   bevel_angle_deg: 43.249295835255396
#   noise_std: 2.5330074665363025
#   seed: 1724258153
name: suite_s91357_083
seed: 1724258153
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.0053236729573078395, k_t: 19525.461135745732}
  - {thickness: 0.08124164131362899, k_t: 5115.609259771494}
  - {thickness: 0.013434685729063176, k_t: 45922.39905624819}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 43.249295835255396,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.06463158171974326, 0.0348304043632797, -0.9973011589165505]
  roll_deg: 93.1663200694054
  standoff: 0.002
target: [0.4576745532080604, 0.014798190975469605, 0.1551618311110544]
cameras:
  rate_hz: 30.0
  noise_std: 2.5330074665363025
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
