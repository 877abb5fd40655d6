# suite_s91357_097: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 6.369636842423272
#   tilt_azimuth_deg: 342.81209594266676
#   roll_deg: -91.33777755648936
#   depth_mm: 61.0565869699604
#   offset_mm: 8.607468683612131
#   offset_angle_deg: 215.96564735446887
#   layers: [[100.0, 23042.18818884572]]
#   bevel_angle_deg: 44.319337151827966
#   noise_std: 2.1081044773689377
#   seed: 807699155
name: suite_s91357_097
seed: 807699155
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 23042.18818884572}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 44.319337151827966,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.10598768510827297, -0.03278415115658001, -0.9938268511357158]
  roll_deg: -91.33777755648936
  standoff: 0.002
target: [0.4495614826580654, 0.0030507613515191982, 0.1584167564407606]
cameras:
  rate_hz: 30.0
  noise_std: 2.1081044773689377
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
