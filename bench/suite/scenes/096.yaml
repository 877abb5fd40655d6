# suite_s91357_096: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 0.30238159358992256
#   tilt_azimuth_deg: 132.94647071660134
#   roll_deg: 135.79746651499323
#   depth_mm: 51.04136539087428
#   offset_mm: 17.086694770901772
#   offset_angle_deg: 251.5430953644805
#   layers: [[100.0, 7062.902634947712]]
#   bevel_angle_deg: 33.28764047581665
#   noise_std: 2.0790289249529956
#   seed: 87487107
name: suite_s91357_096
seed: 87487107
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 7062.902634947712}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 33.28764047581665,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.003595659160954743, 0.0038631020067069273, -0.9999860737420717]
  roll_deg: 135.79746651499323
  standoff: 0.002
target: [0.4444072341929706, 0.01640484727332203, 0.1690414082246634]
cameras:
  rate_hz: 30.0
  noise_std: 2.0790289249529956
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
