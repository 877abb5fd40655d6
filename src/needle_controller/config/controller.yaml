# needle_controller node parameters (ros2 --params-file). Defaults of
# needle_controller.control.ControllerConfig; reasons in src/needle_controller/README.md.
# Units: m, rad, s. Ranges are in the parameter descriptors (ros2 param describe).
needle_controller:
  ros__parameters:
    strategy: fused            # none | tip | base | fused; changeable at run time when not inserting
    rate: 30.0                 # Hz, the watchdog timer and the step dt
    trigger: tip               # tip: a period per tracked tip (timer as watchdog); timer: timer only
    timeout: 0.3               # s, tip / base pose / springs older than this: zero twist
    diagnostics_rate: 5.0      # Hz (and at once on a change of phase or reason)
    spacing: 0.0025            # m, spring spacing of /needle/model/springs (as model_update)
    speed: 0.001               # m/s, |v_t^d| of eq. 25
    insertion_speed: 0.001     # m/s, duty-cycling insertion phase and strategy none
    rotation_speed: 0.5        # rad/s, duty-cycling rotation phase
    omega_z_max: 0.5           # rad/s, eq. 15 (the driver saturates at 0.7 rad/s)
    lambda_dm: 0.5             # 1/s, tissue-deformation task
    l_dc: 0.01                 # m, duty-cycle insertion length L_DC
    k_nat: 0.0                 # 1/m, 0 = natural curvature from the model's K_T
    cut_offset: 0.0003         # m, cut offset used in the K_nat formula
    dc_exit_factor: 10.0       # abandon a cycle when theta_d > this * theta_DC
    damp_threshold_v: 0.03     # tip-velocity task: damping below this singular value
    damping_v: 0.03
    damp_threshold_dm: 0.03    # d_m task
    damping_dm: 0.03
    cond_max: 1.0e+7           # hold above this condition number of tJb
    min_axial_gain: 0.5        # hold if insertion advances the tip less than this
    max_linear: 0.05           # m/s, a faster twist is refused (zero twist)
    max_angular: 1.0           # rad/s
    max_depth: 0.09            # m, stop at this depth
    pre_insert: 0.005          # m, straight insertion before steering (the paper's protocol) [0, 0.03]
    tracking_timeout: 3.0      # s in the tissue without a tracked tip: the run ends, tracking lost (0, 60]
    max_track_gap: 0.002       # m, a tracked tip this far along the needle from the model's tip is not used [0, 0.05]
    # tissue-safety bounds, constraints of the law on the model's estimates (0 = off):
    max_surface_stretch: 0.0016 # m, needle's distance from its cut path at the surface (judged: 2 mm) [0, 0.02]
    max_d_m: 0.001             # m, d_m of eq. 16 [0, 0.02]
    max_lateral_speed: 0.005   # m/s, base speed across its own axis [0, 0.05]
    max_swing: 0.001           # m, tip axis swing away from the target past the run's start value [0, 0.05]
    max_tilt: 0.17453292519943295 # rad (10 deg), base axis tilt from its axis at the first step [0, 1]
    min_progress: 0.25         # the tip advances >= this * speed along its axis when bounds bind [0, 1]
    safety_gain: 1.0           # 1/s, barrier rate: d(stretch)/dt <= gain (bound - stretch) (0, 100]
    safety_timeout: 1.0        # s with no admissible motion: the run ends, safety bound (0, 60]
    max_axis_mismatch_deg: 30.0
    frame_id: world
    base_frame: needle_base
