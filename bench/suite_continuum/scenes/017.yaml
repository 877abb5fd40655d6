# suite_s91357_017: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 5.754538754717271
#   tilt_azimuth_deg: 66.20045930186163
#   roll_deg: 13.802445013364007
#   depth_mm: 88.28252003214847
#   offset_mm: 9.488790479552158
#   offset_angle_deg: 107.64230572055898
#   layers: []
#   bevel_angle_deg: 17.95036197559466
#   noise_std: 3.0890465401089946
#   seed: 848239672
#   world: "continuum"
#   young_pa: 28441.448506902125
#   poisson: 0.4712385445637264
name: suite_s91357_017
seed: 848239672
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 19373.52998501972}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 17.95036197559466,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.04046149195415016, 0.0917404746036571, -0.994960578610198]
  roll_deg: 13.802445013364007
  standoff: 0.002
target: [0.45073232292681875, -0.0009052926041944517, 0.13121664212014064]
cameras:
  rate_hz: 30.0
  noise_std: 3.0890465401089946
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
physics: {model: continuum, young: 28441.448506902125, poisson: 0.4712385445637264,
  max_depth: 0.095}
controller: {}
