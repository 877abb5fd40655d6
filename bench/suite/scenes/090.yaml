# suite_s91357_090: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 7.035544222682674
#   tilt_azimuth_deg: 60.18072278833883
#   roll_deg: -1.2060829598533473
#   depth_mm: 76.5965500071089
#   offset_mm: 13.47159156418368
#   offset_angle_deg: 118.37891541462096
#   layers: [[100.0, 22487.02618144976]]
#   bevel_angle_deg: 44.72921364121103
#   noise_std: 1.8942801763746215
#   seed: 1230752105
name: suite_s91357_090
seed: 1230752105
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 22487.02618144976}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 44.72921364121103,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.0609076425432997, 0.10626781680635014, -0.9924703573361925]
  roll_deg: -1.2060829598533473
  standoff: 0.002
target: [0.44835143850764736, -0.0036457602863892106, 0.14233079162754494]
cameras:
  rate_hz: 30.0
  noise_std: 1.8942801763746215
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
