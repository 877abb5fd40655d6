# suite_s91357_094: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 0.0736931764413633
#   tilt_azimuth_deg: 264.38089724113564
#   roll_deg: -108.91042127953988
#   depth_mm: 87.593720213941
#   offset_mm: 10.927435199613845
#   offset_angle_deg: 30.26126910424885
#   layers: [[9.649927767806247, 7849.226862082364], [56.70403727088936, 8366.87965399219], [33.646034961304395, 32608.069885327426]]
#   bevel_angle_deg: 35.25492962700133
#   noise_std: 1.6736881816151685
#   seed: 16205069
name: suite_s91357_094
seed: 16205069
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.009649927767806247, k_t: 7849.226862082364}
  - {thickness: 0.05670403727088936, k_t: 8366.87965399219}
  - {thickness: 0.033646034961304395, k_t: 32608.069885327426}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 35.25492962700133,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.0001259367445520005, -0.0012800078317306688, -0.9999991728596015]
  roll_deg: -108.91042127953988
  standoff: 0.002
target: [0.4594273931371544, -0.005618930109774857, 0.13241221235800657]
cameras:
  rate_hz: 30.0
  noise_std: 1.6736881816151685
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
