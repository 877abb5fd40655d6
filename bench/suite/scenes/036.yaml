# suite_s91357_036: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 0.8598912097501392
#   tilt_azimuth_deg: 59.06110542321363
#   roll_deg: -21.862719756827005
#   depth_mm: 87.54495008476856
#   offset_mm: 14.35108244332919
#   offset_angle_deg: 287.60060504419044
#   layers: [[30.618488064977136, 32558.914342004427], [53.70974415058165, 10020.758800028454], [15.671767784441215, 20081.80998736376]]
#   bevel_angle_deg: 35.56024447339665
#   noise_std: 1.1211340513334225
#   seed: 714697848
name: suite_s91357_036
seed: 714697848
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.030618488064977138, k_t: 32558.914342004427}
  - {thickness: 0.05370974415058165, k_t: 10020.758800028454}
  - {thickness: 0.015671767784441216, k_t: 20081.80998736376}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 35.56024447339665,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.007715643116107803, 0.012872062328516983, -0.9998873830900736]
  roll_deg: -21.862719756827005
  standoff: 0.002
target: [0.455013457398697, 0.014805022781386533, 0.13267446880783418]
cameras:
  rate_hz: 30.0
  noise_std: 1.1211340513334225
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
