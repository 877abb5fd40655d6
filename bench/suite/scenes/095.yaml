# suite_s91357_095: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 5.109675721524711
#   tilt_azimuth_deg: 264.24137439847175
#   roll_deg: -29.241592911136138
#   depth_mm: 62.14268155086782
#   offset_mm: 3.4747904417197506
#   offset_angle_deg: 209.4850643100821
#   layers: [[100.0, 27579.18731470146]]
#   bevel_angle_deg: 40.95421417766602
#   noise_std: 3.22833317824575
#   seed: 443810548
name: suite_s91357_095
seed: 443810548
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 27579.18731470146}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 40.95421417766602,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.0089363396254482, -0.08861303957538315, -0.9960260393440075]
  roll_deg: -29.241592911136138
  standoff: 0.002
target: [0.44641868436057686, -0.0038030996695263813, 0.15797986093097738]
cameras:
  rate_hz: 30.0
  noise_std: 3.22833317824575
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
