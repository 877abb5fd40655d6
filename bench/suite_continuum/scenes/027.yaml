# suite_s91357_027: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 5.489248513704354
#   tilt_azimuth_deg: 145.55458547879425
#   roll_deg: 130.24877126895706
#   depth_mm: 82.92639431824031
#   offset_mm: 9.529248229090753
#   offset_angle_deg: 205.1083189065946
#   layers: []
#   bevel_angle_deg: 17.537845281888295
#   noise_std: 1.8903971794124024
#   seed: 1196946131
#   world: "continuum"
#   young_pa: 9430.424343485827
#   poisson: 0.46637658999598536
name: suite_s91357_027
seed: 1196946131
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 15200.401401919982}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 17.537845281888295,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [-0.0788866420226745, 0.054106704453141086, -0.9954141661859183]
  roll_deg: 130.24877126895706
  standoff: 0.002
target: [0.4348736666939307, 0.00852450522234392, 0.13835368778772775]
cameras:
  rate_hz: 30.0
  noise_std: 1.8903971794124024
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
physics: {model: continuum, young: 9430.424343485827, poisson: 0.46637658999598536,
  max_depth: 0.095}
controller: {}
