# suite_s91357_061: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 7.705609812683616
#   tilt_azimuth_deg: 222.82711678696202
#   roll_deg: 95.46319789372251
#   depth_mm: 65.25614880518933
#   offset_mm: 19.23260878219803
#   offset_angle_deg: 287.58992479133684
#   layers: [[52.67361343246308, 35411.53735043389], [2.42623183497669, 6531.176028474409], [44.90015473256023, 36953.0631641953]]
#   bevel_angle_deg: 42.2750942217681
#   noise_std: 2.772400474055055
#   seed: 407696615
name: suite_s91357_061
seed: 407696615
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.05267361343246308, k_t: 35411.53735043389}
  - {thickness: 0.0024262318349766903, k_t: 6531.176028474409}
  - {thickness: 0.04490015473256023, k_t: 36953.0631641953}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 42.2750942217681,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.09833772935039709, -0.09114822341310193, -0.9909700764174685]
  roll_deg: 95.46319789372251
  standoff: 0.002
target: [0.4492015745994723, 0.012309067874277399, 0.15309628140080464]
cameras:
  rate_hz: 30.0
  noise_std: 2.772400474055055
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
