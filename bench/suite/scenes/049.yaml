# suite_s91357_049: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 6.972900819865851
#   tilt_azimuth_deg: 108.01751632603013
#   roll_deg: -53.152414669618096
#   depth_mm: 58.25305360972142
#   offset_mm: 6.06806312687511
#   offset_angle_deg: 346.0754433729845
#   layers: [[62.43796590649068, 8238.422776701009], [27.038745387939294, 10935.92660263975], [10.523288705570025, 34023.60698895391]]
#   bevel_angle_deg: 21.036279649477297
#   noise_std: 3.4592975979080665
#   seed: 1654189607
name: suite_s91357_049
seed: 1654189607
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.062437965906490686, k_t: 8238.422776701009}
  - {thickness: 0.027038745387939295, k_t: 10935.92660263975}
  - {thickness: 0.010523288705570025, k_t: 34023.60698895391}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 21.036279649477297,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.03754992351002609, 0.11544667773484994, -0.9926036811559672]
  roll_deg: -53.152414669618096
  standoff: 0.002
target: [0.45370450880368457, 0.008175601220400425, 0.16212361617915966]
cameras:
  rate_hz: 30.0
  noise_std: 3.4592975979080665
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
