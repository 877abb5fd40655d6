# suite_s91357_059: a scene of scripts/scene_suite.py (drawn parameters below).
# Re-run: scripts/run_experiment.py --scene THIS_FILE, or scripts/start_cell.py --scene THIS_FILE
#   tilt_deg: 6.940153629112693
#   tilt_azimuth_deg: 50.296929302452675
#   roll_deg: -2.630060079650093
#   depth_mm: 71.76670084331646
#   offset_mm: 15.491160577033199
#   offset_angle_deg: 320.63638278448764
#   layers: [[15.702273978703342, 7956.1930385952255], [41.779003966470654, 44094.06734225341], [42.51872205482601, 12519.57199428439]]
#   bevel_angle_deg: 32.320238724909494
#   noise_std: 3.199730198220968
#   seed: 1510384995
name: suite_s91357_059
seed: 1510384995
phantom:
  box_min: [0.4, -0.05, 0.12]
  box_max: [0.5, 0.05, 0.22]
  layers:
  - {thickness: 0.015702273978703343, k_t: 7956.1930385952255}
  - {thickness: 0.041779003966470656, k_t: 44094.06734225341}
  - {thickness: 0.04251872205482601, k_t: 12519.57199428439}
needle: {length: 0.126, d_out: 0.0007, d_in: 0.00048, young: 200000000000.0, bevel_angle_deg: 32.320238724909494,
  beveled: true}
insertion:
  point: [0.45, 0.0, 0.22]
  direction: [0.07718892447488881, 0.09296437084646568, -0.9926729046828722]
  roll_deg: -2.630060079650093
  standoff: 0.002
target: [0.4674095209207833, 0.01645430696385943, 0.1505982725747737]
cameras:
  rate_hz: 30.0
  noise_std: 3.199730198220968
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
