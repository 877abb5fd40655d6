# suite_s91357_054: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 4.722961960917058
#   tilt_azimuth_deg: 240.86378926738078
#   roll_deg: 64.96362668271158
#   depth_mm: 61.10412265686903
#   offset_mm: 5.579401785064803
#   offset_angle_deg: 260.52302344582876
#   layers: [[8.314799274701187, 34915.094347974], [71.90107986973634, 8571.108327028216], [19.784120855562477, 21213.53180335968]]
#   bevel_angle_deg: 33.586729998875725
#   noise_std: 1.7106586738472072
#   seed: 1927049873
name: suite_s91357_054
seed: 1927049873
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.008314799274701187, k_t: 34915.094347974}
  - {thickness: 0.07190107986973633, k_t: 8571.108327028216}
  - {thickness: 0.019784120855562477, k_t: 21213.53180335968}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 33.586729998875725,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.04008930255000314, -0.07191926218991872, -0.9966044689580276]
  roll_deg: 64.96362668271158
  standoff: 0.002
target: [0.4466165569695744, 0.0010944389088421288, 0.15874481208355037]
cameras:
  rate_hz: 30.0
  noise_std: 1.7106586738472072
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
