# Example stereo calibration for the capture node (stereo_capture, parameter calibration):
# the cameras of config/scenes/default.yaml (0.32 m in front of the needle axis,
# f = 1200 px, 640x480, no distortion), world = robot base.
# A real rig gets its own file from scripts/calibrate_stereo.py.
# Stereo calibration (ROS camera_info YAML per camera). Images are not rectified
# (rectification_matrix = I); projection_matrix = K [R | t] maps the world frame
# to undistorted pixels of this camera (stereo_tracker convention).
left:
  image_width: 640
  image_height: 480
  camera_name: left
  camera_matrix:
    rows: 3
    cols: 3
    data: [1200.0, 0.0, 319.5, 0.0, 1200.0, 239.5, 0.0, 0.0, 1.0]
  distortion_model: plumb_bob
  distortion_coefficients:
    rows: 1
    cols: 5
    data: [0.0, 0.0, 0.0, 0.0, 0.0]
  rectification_matrix:
    rows: 3
    cols: 3
    data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
  projection_matrix:
    rows: 3
    cols: 4
    data: [1241.194110947548, 38.95419039238104, 0.0, -452.90454229898387, 54.32988934879609,
      233.25632493749785, -1200.0000000000002, 261.1348281240758, 0.2268471371557248,
      0.9739303755219118, 0.0, 0.22853790448465877]
right:
  image_width: 640
  image_height: 480
  camera_name: right
  camera_matrix:
    rows: 3
    cols: 3
    data: [1200.0, 0.0, 319.5, 0.0, 1200.0, 239.5, 0.0, 0.0, 1.0]
  distortion_model: plumb_bob
  distortion_coefficients:
    rows: 1
    cols: 5
    data: [0.0, 0.0, 0.0, 0.0, 0.0]
  rectification_matrix:
    rows: 3
    cols: 3
    data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
  projection_matrix:
    rows: 3
    cols: 4
    data: [1096.23879030504, 583.3873195661206, 0.0, -387.6746480098552, -54.32988934879609,
      233.25632493749785, -1200.0000000000002, 310.03172853799225, -0.2268471371557248,
      0.9739303755219118, 0.0, 0.4327003279248111]
