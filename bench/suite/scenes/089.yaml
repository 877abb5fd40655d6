# suite_s91357_089: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 2.371385159548642
#   tilt_azimuth_deg: 248.63520188674175
#   roll_deg: 20.4374228791265
#   depth_mm: 58.974892343378365
#   offset_mm: 5.031820165103216
#   offset_angle_deg: 326.37750753863634
#   layers: [[66.08064888537598, 31786.295604369596], [2.3845540204635256, 6562.707605225925], [31.534797094160496, 7122.370403108889]]
#   bevel_angle_deg: 21.734376212831275
#   noise_std: 1.4690735083573954
#   seed: 1909106340
name: suite_s91357_089
seed: 1909106340
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.06608064888537599, k_t: 31786.295604369596}
  - {thickness: 0.0023845540204635255, k_t: 6562.707605225925}
  - {thickness: 0.031534797094160495, k_t: 7122.370403108889}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 21.734376212831275,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.015073712344671628, -0.03853325151601149, -0.999143619167812]
  roll_deg: 20.4374228791265
  standoff: 0.002
target: [0.4532989495790929, 0.0005116482077904961, 0.1609050569940788]
cameras:
  rate_hz: 30.0
  noise_std: 1.4690735083573954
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
