# suite_s91357_098: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 4.283213842250407
#   tilt_azimuth_deg: 305.933033239606
#   roll_deg: 75.31894018808589
#   depth_mm: 85.7227850006906
#   offset_mm: 15.048541626873238
#   offset_angle_deg: 27.28001673868066
#   layers: [[49.678444687570966, 48824.111626201215], [30.26670580386689, 20668.584437203637], [20.054849508562143, 30981.06586074047]]
#   bevel_angle_deg: 18.502573925008985
#   noise_std: 2.232404915393101
#   seed: 67967067
name: suite_s91357_098
seed: 67967067
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.04967844468757097, k_t: 48824.111626201215}
  - {thickness: 0.03026670580386689, k_t: 20668.584437203637}
  - {thickness: 0.020054849508562143, k_t: 30981.06586074047}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 18.502573925008985,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.04382901562467691, -0.06047397631073744, -0.997207057525437]
  roll_deg: 75.31894018808589
  standoff: 0.002
target: [0.46710073034207017, -0.01206871652925255, 0.13552062040666543]
cameras:
  rate_hz: 30.0
  noise_std: 2.232404915393101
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
