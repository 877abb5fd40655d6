# suite_s91357_069: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 2.4086735365658534
#   tilt_azimuth_deg: 280.993990751555
#   roll_deg: 92.16867239849495
#   depth_mm: 68.87300427883048
#   offset_mm: 0.8835751553959059
#   offset_angle_deg: 68.20736922982339
#   layers: [[21.69864547328982, 19391.690910206573], [6.1988343672249115, 10884.857540763025], [72.10252015948527, 7843.685702040972]]
#   bevel_angle_deg: 43.59170420375922
#   noise_std: 3.4652054965399315
#   seed: 1722051848
name: suite_s91357_069
seed: 1722051848
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.02169864547328982, k_t: 19391.690910206573}
  - {thickness: 0.006198834367224911, k_t: 10884.857540763025}
  - {thickness: 0.07210252015948526, k_t: 7843.685702040972}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 43.59170420375922,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.00801478410315271, -0.04125559049400777, -0.9991164794400954]
  roll_deg: 92.16867239849495
  standoff: 0.002
target: [0.4508797460704588, -0.00366112717365023, 0.15122432393558818]
cameras:
  rate_hz: 30.0
  noise_std: 3.4652054965399315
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
