# suite_s91357_000: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 2.845293946280548
#   tilt_azimuth_deg: 319.6064285522531
#   roll_deg: -165.02143396189194
#   depth_mm: 67.93923278557355
#   offset_mm: 2.230285846981661
#   offset_angle_deg: 14.469945311006178
#   layers: []
#   bevel_angle_deg: 38.77691839638154
#   noise_std: 1.298358950522109
#   seed: 275091139
#   world: "continuum"
#   young_pa: 16906.343798707025
#   poisson: 0.4796548835520393
name: suite_s91357_000
seed: 275091139
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 7797.076657237721}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 38.77691839638154,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.03780586780030779, -0.03216800199240723, -0.9987672081159263]
  roll_deg: -165.02143396189194
  standoff: 0.002
target: [0.45472581671986717, -0.002742467229619222, 0.15224412161091638]
cameras:
  rate_hz: 30.0
  noise_std: 1.298358950522109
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
physics: {model: continuum, young: 16906.343798707025, poisson: 0.4796548835520393,
  max_depth: 0.095}
controller: {}
