# The two locomotion terms of the problem layer offline (docs/extending.md): a commanded base
# velocity instead of a goal, a piecewise-constant schedule in absolute time (stand still until
# 0.4 s, then 0.25 m/s forward in the heading frame), and the swing-foot clearance term, which
# makes a foot lift to 4 cm before it moves horizontally instead of sliding along the ground.
# No gait is given.
robot: ../models/anymal/anymal.yaml
horizon: 3.0
dt: 0.01
mu: 0.7
initial_guess: gravity_compensation
costs:
  regularization:
    base_position: [0, 0, 10]
    base_orientation: [10, 10, 10]
    joint_position: 1
    base_linear_velocity: [0, 0, 0.1]
    base_angular_velocity: [0.1, 0.1, 0.1]
    joint_velocity: 0.01
  input: 1e-3
  base_velocity:
    - {name: stand, weights: {linear: [200, 200, 10], angular: [10, 10, 50]}, windows: [[0.0, 0.4]]}
    - {name: forward, linear: [0.25, 0, 0], weights: {linear: [200, 200, 10], angular: [10, 10, 50]},
       windows: [[0.4, 3.0]]}
  foot_clearance: {clearance: 0.04, weight: 3e4}
solver:
  max_iterations: 300
