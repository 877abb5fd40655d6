# suite_s91357_023: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 1.0492160632900234
#   tilt_azimuth_deg: 137.60335798727888
#   roll_deg: -40.71875189142517
#   depth_mm: 50.821850488180814
#   offset_mm: 0.6741520170353277
#   offset_angle_deg: 338.1121673701939
#   layers: []
#   bevel_angle_deg: 16.25947774781838
#   noise_std: 2.8546516492769882
#   seed: 1156865391
#   world: "continuum"
#   young_pa: 42719.11508327497
#   poisson: 0.466431779667759
name: suite_s91357_023
seed: 1156865391
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 5103.093248786848}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 16.25947774781838,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.013522765028780644, 0.012346528028755936, -0.9998323349800263]
  roll_deg: -40.71875189142517
  standoff: 0.002
target: [0.4499382888790927, 0.0008787718738885427, 0.16918131328225514]
cameras:
  rate_hz: 30.0
  noise_std: 2.8546516492769882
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
physics: {model: continuum, young: 42719.11508327497, poisson: 0.466431779667759,
  max_depth: 0.095}
controller: {}
