# suite_s91357_053: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 4.23103877291744
#   tilt_azimuth_deg: 245.10611239325752
#   roll_deg: -45.97294290387478
#   depth_mm: 50.4249662191686
#   offset_mm: 8.862821780997702
#   offset_angle_deg: 234.29353093897916
#   layers: [[58.98442000870389, 5766.563820812517], [41.01557999129611, 33361.29378249056]]
#   bevel_angle_deg: 25.933778355296674
#   noise_std: 2.598063720493628
#   seed: 1414986902
name: suite_s91357_053
seed: 1414986902
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.058984420008703894, k_t: 5766.563820812517}
  - {thickness: 0.04101557999129611, k_t: 33361.29378249056}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 25.933778355296674,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.03105623471843878, -0.06692362431339591, -0.9972746556460125]
  roll_deg: -45.97294290387478
  standoff: 0.002
target: [0.44324887102658295, 0.0038060116724998173, 0.16939206227419354]
cameras:
  rate_hz: 30.0
  noise_std: 2.598063720493628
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
