# suite_s91357_040: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 7.288547500451039
#   tilt_azimuth_deg: 12.614424216680128
#   roll_deg: 154.8989530291131
#   depth_mm: 51.93172930340418
#   offset_mm: 10.499146071841581
#   offset_angle_deg: 29.941540592060623
#   layers: [[33.76605599598801, 20634.46581659856], [66.23394400401199, 14919.389334873866]]
#   bevel_angle_deg: 29.951844237752685
#   noise_std: 1.0875016956100265
#   seed: 154979017
name: suite_s91357_040
seed: 154979017
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.03376605599598801, k_t: 20634.46581659856}
  - {thickness: 0.06623394400401199, k_t: 14919.389334873866}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 29.951844237752685,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.12380401896772464, 0.027706203705795504, -0.9919198209349646]
  roll_deg: 154.8989530291131
  standoff: 0.002
target: [0.46547517051896653, -0.0037994503464864908, 0.16947060408877412]
cameras:
  rate_hz: 30.0
  noise_std: 1.0875016956100265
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
