# suite_s91357_037: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 4.104657730097899
#   tilt_azimuth_deg: 209.55305777224788
#   roll_deg: 88.84758251882658
#   depth_mm: 50.85199967477378
#   offset_mm: 15.327993923669334
#   offset_angle_deg: 118.3899696692444
#   layers: [[18.093710453860943, 44996.8767868405], [6.69106412688663, 7005.421136645929], [75.21522541925242, 35273.91883216794]]
#   bevel_angle_deg: 29.501966012515954
#   noise_std: 2.6744113996342684
#   seed: 298930901
name: suite_s91357_037
seed: 298930901
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.018093710453860944, k_t: 44996.8767868405}
  - {thickness: 0.00669106412688663, k_t: 7005.421136645929}
  - {thickness: 0.07521522541925242, k_t: 35273.91883216794}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 29.501966012515954,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.06226611368438026, -0.035304629561172564, -0.99743496741301]
  roll_deg: 88.84758251882658
  standoff: 0.002
target: [0.4395894598530605, -0.015271428762883574, 0.17020765735540883]
cameras:
  rate_hz: 30.0
  noise_std: 2.6744113996342684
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
