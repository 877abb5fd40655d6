# suite_s91357_004: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 3.138363143980226
#   tilt_azimuth_deg: 193.0324994554311
#   roll_deg: 46.10585960391148
#   depth_mm: 89.96316987585254
#   offset_mm: 5.818628616926029
#   offset_angle_deg: 37.08616493756196
#   layers: []
#   bevel_angle_deg: 33.954703760700035
#   noise_std: 1.711375935397886
#   seed: 1196722090
#   world: "continuum"
#   young_pa: 41878.19426272738
#   poisson: 0.48233874667118526
name: suite_s91357_004
seed: 1196722090
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 13703.045225539889}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 33.954703760700035,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.053337218085223, -0.012345737851960203, -0.9985002373178586]
  roll_deg: 46.10585960391148
  standoff: 0.002
target: [0.4498390092744177, -0.004619116851002362, 0.1299674158174038]
cameras:
  rate_hz: 30.0
  noise_std: 1.711375935397886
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
  realism: {enabled: true}
physics: {model: continuum, young: 41878.19426272738, poisson: 0.48233874667118526,
  max_depth: 0.095}
controller: {}
