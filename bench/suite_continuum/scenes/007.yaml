# suite_s91357_007: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 0.2985455078470274
#   tilt_azimuth_deg: 46.14826227526719
#   roll_deg: -126.74000922508358
#   depth_mm: 66.44328398166152
#   offset_mm: 13.487977716970356
#   offset_angle_deg: 340.2047849529663
#   layers: []
#   bevel_angle_deg: 24.22099251427307
#   noise_std: 2.4906331118577736
#   seed: 971713195
#   world: "continuum"
#   young_pa: 12279.900593047545
#   poisson: 0.46629355915630943
name: suite_s91357_007
seed: 971713195
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.1, k_t: 20656.69965395178}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 24.22099251427307,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.0036098608383196822, 0.0037575301781813566, -0.9999864248437016]
  roll_deg: -126.74000922508358
  standoff: 0.002
target: [0.46293066672384187, 0.004817460071501679, 0.15362059456655536]
cameras:
  rate_hz: 30.0
  noise_std: 2.4906331118577736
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
physics: {model: continuum, young: 12279.900593047545, poisson: 0.46629355915630943,
  max_depth: 0.095}
controller: {}
