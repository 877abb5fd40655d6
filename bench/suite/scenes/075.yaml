# suite_s91357_075: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 0.512541041367438
#   tilt_azimuth_deg: 73.6478496313479
#   roll_deg: -119.6134436809441
#   depth_mm: 63.28042835321474
#   offset_mm: 2.852885334733024
#   offset_angle_deg: 296.0397591026525
#   layers: [[58.40738242558273, 6174.210861485941], [3.560227770284378, 15789.720813826198], [38.03238980413289, 26415.707401599506]]
#   bevel_angle_deg: 19.341435177397024
#   noise_std: 1.7486703794025145
#   seed: 879814585
name: suite_s91357_075
seed: 879814585
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.058407382425582736, k_t: 6174.210861485941}
  - {thickness: 0.003560227770284378, k_t: 15789.720813826198}
  - {thickness: 0.03803238980413289, k_t: 26415.707401599506}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 19.341435177397024,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.002518492384270669, 0.00858356253211785, -0.9999599890247447]
  roll_deg: -119.6134436809441
  standoff: 0.002
target: [0.4514117135430015, 0.0031063649789341862, 0.1567472599108178]
cameras:
  rate_hz: 30.0
  noise_std: 1.7486703794025145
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
