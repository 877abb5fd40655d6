# suite_s91357_055: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 2.2244138526559363
#   tilt_azimuth_deg: 152.6840886591038
#   roll_deg: -90.72815620989444
#   depth_mm: 89.22012498062145
#   offset_mm: 14.830582729211166
#   offset_angle_deg: 298.51106557046745
#   layers: [[100.0, 30849.990487552146]]
#   bevel_angle_deg: 42.495213480378226
#   noise_std: 3.993945789855724
#   seed: 1197279296
name: suite_s91357_055
seed: 1197279296
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 30849.990487552146}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 42.495213480378226,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.03448548316555544, 0.017811414913473354, -0.9992464685700011]
  roll_deg: -90.72815620989444
  standoff: 0.002
target: [0.4540060543781391, 0.0146190722749699, 0.1308349219717479]
cameras:
  rate_hz: 30.0
  noise_std: 3.993945789855724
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
