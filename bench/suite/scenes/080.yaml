# suite_s91357_080: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 2.475476917832662
#   tilt_azimuth_deg: 178.48140663577647
#   roll_deg: 7.646096886464619
#   depth_mm: 57.40540148946259
#   offset_mm: 17.330990565479162
#   offset_angle_deg: 268.9259583023658
#   layers: [[56.01595683875373, 8096.84501645841], [43.98404316124627, 39501.01369169432]]
#   bevel_angle_deg: 29.313602406052837
#   noise_std: 3.961837850336218
#   seed: 815670833
name: suite_s91357_080
seed: 815670833
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.05601595683875373, k_t: 8096.84501645841}
  - {thickness: 0.043984043161246274, k_t: 39501.01369169432}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 29.313602406052837,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.04317661230068697, 0.0011446405873529455, -0.9990667995425341]
  roll_deg: 7.646096886464619
  standoff: 0.002
target: [0.447197728395081, 0.01739364283373765, 0.16268201140155253]
cameras:
  rate_hz: 30.0
  noise_std: 3.961837850336218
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
