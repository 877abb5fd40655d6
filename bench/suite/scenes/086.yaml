# suite_s91357_086: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 5.50986850746848
#   tilt_azimuth_deg: 41.098723586011886
#   roll_deg: 81.50771279303433
#   depth_mm: 68.68877958228106
#   offset_mm: 6.116043779590576
#   offset_angle_deg: 203.2524972507144
#   layers: [[81.03992476509961, 41256.005859519035], [18.960075234900387, 14038.183270180905]]
#   bevel_angle_deg: 20.84083064471698
#   noise_std: 3.424002457094536
#   seed: 363786137
name: suite_s91357_086
seed: 363786137
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.08103992476509961, k_t: 41256.005859519035}
  - {thickness: 0.018960075234900387, k_t: 14038.183270180905}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 20.84083064471698,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.07235645014021737, 0.06311771596970389, -0.9953796753268945]
  roll_deg: 81.50771279303433
  standoff: 0.002
target: [0.4493545531540547, 0.006745180177603341, 0.1513731803537583]
cameras:
  rate_hz: 30.0
  noise_std: 3.424002457094536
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
