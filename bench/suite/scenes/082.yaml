# suite_s91357_082: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 5.104504296485441
#   tilt_azimuth_deg: 139.12596564016528
#   roll_deg: -141.4797036169741
#   depth_mm: 65.67936325077027
#   offset_mm: 4.96669089579731
#   offset_angle_deg: 145.9383648236548
#   layers: [[55.964955234703076, 10504.685338537683], [8.209156516468134, 15351.881986346532], [35.82588824882879, 6931.330608019095]]
#   bevel_angle_deg: 43.37618020080757
#   noise_std: 1.3375094225846393
#   seed: 2002086453
name: suite_s91357_082
seed: 2002086453
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.05596495523470308, k_t: 10504.685338537683}
  - {thickness: 0.008209156516468134, k_t: 15351.881986346532}
  - {thickness: 0.03582588824882879, k_t: 6931.330608019095}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 43.37618020080757,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.06727664147765144, 0.05822350978428189, -0.9960340739251279]
  roll_deg: -141.4797036169741
  standoff: 0.002
target: [0.4414651687153343, 0.0010470359934761186, 0.15469680600421074]
cameras:
  rate_hz: 30.0
  noise_std: 1.3375094225846393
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
