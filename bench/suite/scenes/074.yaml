# suite_s91357_074: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 1.837098672587138
#   tilt_azimuth_deg: 217.12287819042973
#   roll_deg: 96.70415628588603
#   depth_mm: 60.332871461637446
#   offset_mm: 2.7655293733428254
#   offset_angle_deg: 130.10394414374503
#   layers: [[100.0, 16967.954854621035]]
#   bevel_angle_deg: 37.21402563589891
#   noise_std: 1.9941582697084956
#   seed: 575723368
name: suite_s91357_074
seed: 575723368
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 16967.954854621035}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 37.21402563589891,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.025561163777994292, -0.019347805705598416, -0.9994860125688068]
  roll_deg: 96.70415628588603
  standoff: 0.002
target: [0.44667796177509456, -0.0032822026942962426, 0.15978459716129842]
cameras:
  rate_hz: 30.0
  noise_std: 1.9941582697084956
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
