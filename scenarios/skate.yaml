# Paper III-C2: walking on slippery ground (mu = 0.3) without gait hints: the optimizer skates,
# loaded legs pushing the unloaded ones across the ground. A higher joint-velocity penalty than on
# regular ground avoids oscillating torques from frequent stick-slip transitions (paper III-C2).
robot: ../models/anymal/anymal.yaml
horizon: 2.0
dt: 0.01
mu: 0.3
initial_guess: gravity_compensation
costs:
  regularization:
    base_position: [0, 0, 10]
    base_orientation: [10, 10, 10]
    joint_position: 1
    base_linear_velocity: [0.1, 0.1, 0.1]
    base_angular_velocity: [0.1, 0.1, 0.1]
    joint_velocity: 0.03
  input: 1e-3
  goal:
    base_displacement: [0.5, 0, 0]
    weights:
      base_position: [200000, 200000, 200000]
      base_orientation: [500, 500, 500]
      base_linear_velocity: [50, 50, 50]
      base_angular_velocity: [50, 50, 50]
solver:
  max_iterations: 400  # converges (control step) after 317 iterations in the default (AVX2/FMA) build
