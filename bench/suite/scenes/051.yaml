# suite_s91357_051: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 5.636228143390198
#   tilt_azimuth_deg: 59.0228667952129
#   roll_deg: 124.15529859087474
#   depth_mm: 85.32307438131242
#   offset_mm: 13.033370257623373
#   offset_angle_deg: 339.1053902569914
#   layers: [[100.0, 12966.73194196452]]
#   bevel_angle_deg: 22.559622852173597
#   noise_std: 1.145405493210146
#   seed: 685428260
name: suite_s91357_051
seed: 685428260
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 12966.73194196452}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 22.559622852173597,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.05054940126468756, 0.0842044355651459, -0.9951654993331194]
  roll_deg: 124.15529859087474
  standoff: 0.002
target: [0.46645376649459364, 0.011816425628017376, 0.13609802495965787]
cameras:
  rate_hz: 30.0
  noise_std: 1.145405493210146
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
