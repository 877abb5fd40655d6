# suite_s91357_073: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 5.373889128996185
#   tilt_azimuth_deg: 173.45490065683467
#   roll_deg: -95.88201276508184
#   depth_mm: 89.27304985084339
#   offset_mm: 4.338224344052355
#   offset_angle_deg: 183.60356413579458
#   layers: [[100.0, 22787.621019636466]]
#   bevel_angle_deg: 34.01751866434829
#   noise_std: 2.1301899120418244
#   seed: 2010529268
name: suite_s91357_073
seed: 2010529268
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 22787.621019636466}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 34.01751866434829,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.09304420607544947, 0.01067524368927932, -0.9956047483253401]
  roll_deg: -95.88201276508184
  standoff: 0.002
target: [0.4373830681516188, 0.0012256647153523442, 0.13152509736162835]
cameras:
  rate_hz: 30.0
  noise_std: 2.1301899120418244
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
