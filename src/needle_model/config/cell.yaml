# Defaults of every node of the cell (node name, then ros__parameters).
# scripts/start_cell.py passes this file to each node with --params-file and then
# overrides what the scene decides (insertion point and direction, needle geometry,
# strategy, ...). Each node declares its parameters with type, description and range:
# a bad value stops the start with a message naming it.

sim_phantom:
  ros__parameters:
    frame_id: world
    publish_clock: false     # true: the phantom is the cell's clock (start_cell --speed)
    speed: 1.0               # simulated seconds per wall second with publish_clock
    clock_step: 0.01         # simulated time between /clock messages (s)
    noise_delay: 0.5         # frame periods after a frame: the next frame's noise drawn (0..0.9)

viper_driver:
  ros__parameters:
    frame_id: world
    start_enabled: false     # start_cell enables the robot once the graph is up
    command_timeout: 0.1     # s: an older command stops the robot

model_update:
  ros__parameters:
    frame_id: world
    spacing: 0.0025          # tracked-tip advance between springs (m)
    k_t_initial: 10000.0     # first K_T estimate (N/m^2)
    shape_noise: 0.00025     # tracking noise of the shape points (m)
    min_fit_depth: 0.015     # no K_T fit before this depth (m)
    max_jump_sigma: 5.0      # gate on a K_T fit (standard deviations)
    pair_tolerance: 0.02     # tracked tip and shape paired within (s)
