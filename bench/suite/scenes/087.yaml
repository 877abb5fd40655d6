# suite_s91357_087: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 5.336853393887695
#   tilt_azimuth_deg: 54.055165291854934
#   roll_deg: 10.356498396183696
#   depth_mm: 69.7240617871881
#   offset_mm: 6.133222218715391
#   offset_angle_deg: 18.452020302378436
#   layers: [[35.57111437335122, 32702.02877287713], [64.42888562664878, 40839.106111140536]]
#   bevel_angle_deg: 23.67225513939215
#   noise_std: 1.4691667369426127
#   seed: 1242373263
name: suite_s91357_087
seed: 1242373263
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.03557111437335122, k_t: 32702.02877287713}
  - {thickness: 0.06442888562664878, k_t: 40839.106111140536}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 23.67225513939215,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.054598037745092504, 0.0753001078469049, -0.9956650782429953]
  roll_deg: 10.356498396183696
  standoff: 0.002
target: [0.45962398045063313, 0.003314511969303679, 0.1507507818269481]
cameras:
  rate_hz: 30.0
  noise_std: 1.4691667369426127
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
