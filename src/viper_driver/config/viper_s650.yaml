# Adept Viper S650 holding the needle: kinematics, limits and simulated-driver settings.
# Read by viper_driver.kinematics.load_config (validated on load: an unknown key, a
# missing key or a value out of range raises ConfigError naming the key and the range).
# Units: m, rad, s unless a key says _deg. Frames: world = robot base (ViSP F_f).

dh:
  # Classic DH, ViSP vpViper650 (ROBOT_VISION.md 1.1): T_i = Rz(q_i + theta_offset_i)
  # Tz(d_i) Tx(a_i) Rx(alpha_i). Joint origin convention is ViSP's (q3 - pi, q6 - pi).
  a: [0.075, 0.270, 0.090, 0.0, 0.0, 0.0]           # m
  d: [0.335, 0.0, 0.0, 0.295, 0.0, 0.0]             # m
  alpha_deg: [-90.0, 0.0, -90.0, 90.0, -90.0, 0.0]
  theta_offset_deg: [0.0, 0.0, -180.0, 0.0, 0.0, -180.0]
  flange_d: 0.080                                   # m, wrist centre -> flange along z6 (no tool changer)

joints:
  names: [joint_1, joint_2, joint_3, joint_4, joint_5, joint_6]
  position_min_deg: [-170.0, -190.0, -29.0, -190.0, -120.0, -360.0]   # ViSP software limits
  position_max_deg: [170.0, 45.0, 256.0, 190.0, 120.0, 360.0]
  velocity_max: [5.72, 5.24, 6.54, 6.54, 6.54, 10.47]                # rad/s (s650 URDF)

tool:
  # flange -> needle base (needle holder), ViSP TOOL_CUSTOM convention: translation in
  # the flange frame and XYZ Euler angles. Identity rotation: the needle-base z axis is
  # the flange z axis, i.e. the needle axis pointing out of the flange.
  translation: [0.0, 0.0, 0.05]                     # m
  rotation_xyz_deg: [0.0, 0.0, 0.0]

twist_saturation:
  # ViSP vpRobot defaults; the whole twist is scaled (direction kept).
  linear: 0.2                                       # m/s
  angular: 0.7                                      # rad/s

singularity:
  # Condition number sigma_max/sigma_min of the 6x6 needle-base Jacobian (mixed units,
  # m and rad). Measured on this arm: 11 at the default start pose, 13 at the rest pose.
  # 40 is reached at |q5| = 7.5 deg (wrist), 20 deg from the elbow singularity
  # (q3 = 107 deg) or with the wrist centre 80 mm from axis 1 (shoulder); 200 at
  # |q5| = 1.5 deg, 4 deg from the elbow, 17 mm from axis 1. ViSP's simulator cuts the
  # wrist at |sin q5| < 0.1 (5.7 deg), between the two.
  slowdown_condition: 40.0                          # scale 1 below, linearly to 0 ...
  stop_condition: 200.0                             # ... at this value (halt above)
  leaving_multiplier: 2.0                           # moving away: 0 reached at lower + m (stop - lower) (moveit_servo)
  probe_step: 1.0e-4                                # rad, joint-space step used to tell approaching from leaving

dls:
  # Damped least squares q_dot = J^T (J J^T + lambda^2 I)^-1 x with the damping raised
  # only near singularities: lambda^2 = damping_max^2 (1 - (sigma_min/sigma_threshold)^2)
  # for sigma_min < sigma_threshold, 0 elsewhere (exact tracking away from them).
  damping_max: 0.02
  sigma_threshold: 0.02

ik:
  tolerance_position: 1.0e-7                        # m
  tolerance_rotation: 1.0e-7                        # rad
  max_iterations: 200
  damping: 1.0e-3
  max_step: 0.2                                     # rad, largest joint change per Newton step

command:
  frame_id: needle_base                             # the only accepted TwistStamped frame
  timeout: 0.1                                      # s, older commands stop the robot (watchdog)
  future_tolerance: 0.05                            # s, stamps later than now + this are rejected
  # A command above these magnitudes is rejected, not saturated: it is far beyond any
  # sane needle speed (5x the saturation) and most likely a unit or frame bug.
  reject_linear: 1.0                                # m/s
  reject_angular: 3.5                               # rad/s

driver:
  rate: 100.0                                       # Hz, integration and publishing
  diagnostics_rate: 10.0                            # Hz, plus at once on every status change
  start_enabled: false
  world_frame: world
  rest_pose_deg: [0.0, -90.0, 180.0, 0.0, 90.0, 0.0]  # ViSP simulator reposPos, IK seed

start:
  # Start pose: needle axis along direction, tip standoff before insertion_point.
  insertion_point: [0.45, 0.0, 0.22]                # m, world (default scene's phantom surface)
  direction: [0.0, 0.0, -1.0]                       # unit, into the tissue
  roll: 0.0                                         # rad about the needle axis
  standoff: 0.002                                   # m
  needle_length: 0.126                              # m, needle base -> tip
