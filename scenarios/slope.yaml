# Terrain (issue 14): walk 0.5 m up a 20 degree incline. The robot starts on the slope, its base
# pitched with it (the nominal stance rotated about the slope's foot line), and the goal is 0.5 m
# further along the slope; no contact schedule, no foot placement: the gait emerges as on flat
# ground (emerging_gait.yaml).
robot: ../models/anymal/anymal.yaml
horizon: 2.0
dt: 0.01
mu: 0.7
terrain:
  planes:
    - {point: [0, 0, 0], incline: 20}
initial_state:
  base_position: [-0.16693909, 0, 0.45866139]   # R_y(-20 deg) (0, 0, 0.488097)
  base_pitch: -20
initial_guess: gravity_compensation
costs:
  regularization:
    base_position: [0, 0, 0]
    base_orientation: [10, 10, 10]
    joint_position: 1
    base_linear_velocity: [0.1, 0.1, 0.1]
    base_angular_velocity: [0.1, 0.1, 0.1]
    joint_velocity: 0.01
  input: 1e-3
  goal:
    base_displacement: [0.46984631, 0, 0.17101007]   # 0.5 m along the slope
    weights:
      base_position: [200000, 200000, 200000]
      base_orientation: [500, 500, 500]
      base_linear_velocity: [50, 50, 50]
      base_angular_velocity: [50, 50, 50]
solver:
  max_iterations: 300
