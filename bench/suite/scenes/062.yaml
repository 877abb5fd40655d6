# suite_s91357_062: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 6.219693771135941
#   tilt_azimuth_deg: 182.28158455147565
#   roll_deg: -136.10883232660177
#   depth_mm: 85.13603890485092
#   offset_mm: 5.370502371063082
#   offset_angle_deg: 10.914694943622925
#   layers: [[44.2452372962473, 23865.82978833362], [55.7547627037527, 39019.45955735868]]
#   bevel_angle_deg: 44.114409423103375
#   noise_std: 3.0998630555663897
#   seed: 2017065160
name: suite_s91357_062
seed: 2017065160
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.044245237296247304, k_t: 23865.82978833362}
  - {thickness: 0.055754762703752694, k_t: 39019.45955735868}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 44.114409423103375,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.10825517181795997, -0.004313126849782659, -0.994113783583872]
  roll_deg: -136.10883232660177
  standoff: 0.002
target: [0.44602641792787234, -0.0013840831184474176, 0.13479857762007033]
cameras:
  rate_hz: 30.0
  noise_std: 3.0998630555663897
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
