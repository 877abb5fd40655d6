# suite_s91357_076: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 6.988783139641154
#   tilt_azimuth_deg: 291.9721264191414
#   roll_deg: 34.927353701498646
#   depth_mm: 60.7722564386619
#   offset_mm: 7.650786004571605
#   offset_angle_deg: 341.15123408071946
#   layers: [[46.616583836396785, 7202.198692744654], [53.383416163603215, 20291.15515490702]]
#   bevel_angle_deg: 21.711965723909152
#   noise_std: 1.1891128728237188
#   seed: 644804299
name: suite_s91357_076
seed: 644804299
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.04661658383639679, k_t: 7202.198692744654}
  - {thickness: 0.05338341616360322, k_t: 20291.15515490702}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 21.711965723909152,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.04552537984060023, -0.11283728335512098, -0.992569991121737]
  roll_deg: 34.927353701498646
  standoff: 0.002
target: [0.4600123647587002, -0.004401412846327854, 0.1597324150473146]
cameras:
  rate_hz: 30.0
  noise_std: 1.1891128728237188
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
