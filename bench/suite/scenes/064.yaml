# suite_s91357_064: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 5.544941652377503
#   tilt_azimuth_deg: 62.804377906471245
#   roll_deg: -50.17520753864321
#   depth_mm: 50.92650804364977
#   offset_mm: 14.285848269903536
#   offset_angle_deg: 306.0295339840192
#   layers: [[65.89166379302006, 18613.36523142696], [18.167293955565853, 8358.263745159727], [15.941042251414089, 33316.97693485771]]
#   bevel_angle_deg: 40.73999532153801
#   noise_std: 1.2988504341043265
#   seed: 602724425
name: suite_s91357_064
seed: 602724425
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.06589166379302006, k_t: 18613.36523142696}
  - {thickness: 0.018167293955565853, k_t: 8358.263745159727}
  - {thickness: 0.01594104225141409, k_t: 33316.97693485771}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 40.73999532153801,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.0441612022251233, 0.08594455830998361, -0.9953207126926142]
  roll_deg: -50.17520753864321
  standoff: 0.002
target: [0.4605996724056164, 0.015887272748648158, 0.17067621069084102]
cameras:
  rate_hz: 30.0
  noise_std: 1.2988504341043265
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
