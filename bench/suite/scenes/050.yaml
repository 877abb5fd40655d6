# suite_s91357_050: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 4.4749434470578
#   tilt_azimuth_deg: 20.545182566221804
#   roll_deg: 139.47365338322743
#   depth_mm: 54.98608950998783
#   offset_mm: 10.935611096574942
#   offset_angle_deg: 295.1545124381987
#   layers: [[65.86939326701236, 18475.422365149134], [34.130606732987644, 6640.745186323744]]
#   bevel_angle_deg: 15.117535488329871
#   noise_std: 3.4679362962048894
#   seed: 23683476
name: suite_s91357_050
seed: 23683476
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.06586939326701235, k_t: 18475.422365149134}
  - {thickness: 0.034130606732987644, k_t: 6640.745186323744}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 15.117535488329871,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.07306051359347085, 0.027381894382355335, -0.9969515500832986]
  roll_deg: 139.47365338322743
  standoff: 0.002
target: [0.4586333699753379, 0.011400441993884142, 0.16579158298871893]
cameras:
  rate_hz: 30.0
  noise_std: 3.4679362962048894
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
