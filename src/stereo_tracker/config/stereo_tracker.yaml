# Parameters of the stereo_tracker node (stereo_tracker/tracker_node.py), keyed by node
# name then ros__parameters:  stereo_tracker --ros-args --params-file config/stereo_tracker.yaml
# Units SI (m, s). Ranges are in the parameter descriptors (ros2 param describe).
# insertion_point, insertion_direction and needle_diameter default to the scene file
# (parameter scene, default config/scenes/default.yaml): set them here only for a cell
# without a scene file.
stereo_tracker:
  ros__parameters:
    world_frame: world            # frame of /needle/tracked/{shape,tip}
    queue_size: 2                 # stereo pairs waiting for processing (drop-oldest)
    diagnostics_period: 1.0       # s between /diagnostics status messages
    pairing_tolerance: 0.002            # max stamp difference of a left/right pair (s) [0, 1]
    search_half_width: 0.012            # lateral search range around the insertion axis before a track (m) [0.0001, 0.1]
    above_entry: 0.008                  # needle shaft above the entry followed for robustness (m) [0, 0.1]
    entry_tolerance: 0.006              # max needle distance from the projected entry (m) [0.0001, 0.05]; 3 mm lost the paper_shifted fused run (36 % tracked)
    follow_margin: 0.006                # lateral margin around the predicted needle searched while tracking (m; grows with each miss) [0.0001, 0.05]
    reacquire_half_width: 0.03          # half-width around the insertion axis searched to re-acquire a lost needle (m) [0.0001, 0.1]
    reacquire_after: 3                  # frames without the needle before the whole region is searched [1, 1000]
    tight_margin: 0.0015                # lateral margin of the second search around the predicted needle when the follow band holds a second dark line (m) [0.0001, 0.05]
    tight_max_gap: 16                   # missing rows the second, tight search bridges (a stretch of the shaft washed out by a reflection) [0, 50]
    min_contrast: 20.0                  # min needle darkness (grey levels) [1, 255]
    min_snr: 6.0                        # min ridge response / noise [2, 100]
    max_gap: 2                          # missing rows tolerated while following the needle [0, 20]
    max_reprojection_error: 1.0         # outlier limit of triangulated points (px) [0.01, 20]
    max_tip_reprojection_error: 2.0     # max epipolar mismatch of the two tips (px) [0.01, 20]
    min_visible_length: 0.001           # min tip depth past the surface to track (m) [0, 0.1]
    end_weight: 10.0                    # least-squares weight of the tip point in the fit [1, 1000]
    process_noise: 0.0003               # control-point random walk (m/sqrt(s)) [0, 0.1]
    measurement_noise: 0.0001           # control-point measurement noise (m) [1e-06, 0.01]
    length_process_noise: 0.02          # visible-length acceleration noise (m/s^2) [0, 10]
    length_measurement_noise: 0.0001    # visible-length measurement noise (m) [1e-06, 0.01]
    growth_noise: 0.3                   # uncertainty of extrapolated control points (m/m) [0, 10]
    gate_probability: 0.999             # chi-square quantile of the outlier gates [0.5, 0.999999]
    max_rejections: 5                   # rejections in a row before the filter restarts [1, 1000]
    stale_after: 1.0                    # restart the filter after this long without a good frame (s) [0.01, 60]
    shape_points: 21                    # poses in the published shape (entry to tip) [2, 500]
