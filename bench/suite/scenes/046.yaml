# suite_s91357_046: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 2.655001474809475
#   tilt_azimuth_deg: 24.260902726312242
#   roll_deg: -121.61422159477178
#   depth_mm: 54.83152271083875
#   offset_mm: 6.4003133299022075
#   offset_angle_deg: 144.6174691374946
#   layers: [[100.0, 5773.70463124974]]
#   bevel_angle_deg: 38.70255758743286
#   noise_std: 3.037406734003372
#   seed: 895076211
name: suite_s91357_046
seed: 895076211
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 5773.70463124974}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 38.70255758743286,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.042230961698684656, 0.019033328691613546, -0.9989265630029673]
  roll_deg: -121.61422159477178
  standoff: 0.002
target: [0.4471050208389361, -0.0026616924473192127, 0.16493645141762983]
cameras:
  rate_hz: 30.0
  noise_std: 3.037406734003372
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
