# Bolt, the point-footed biped, stands, shifts its base 5 cm to its left and back in 2 s
# (issue: any robot). On two point feet the robot balances like an inverted pendulum about the
# line through its feet, so the start is a balanced pose: legs straight down in the frontal plane
# (HAA 0, feet 24.7 cm apart) and the hips bent so that the centre of mass lies above the feet
# (HFE 0.8608 instead of the SRDF's 0.7854, base lowered so that the feet touch z = 0); the
# initial guess holds it with the scenario's own regulator (initial_guess: balance). The windows
# are references of the running cost, as in hinted_trot.yaml: 5 cm left over [0.7, 1.2) s, back
# over [1.7, 2.0] s; the lateral regularization is weak so that the references set the position.
robot: ../models/bolt/bolt.yaml
horizon: 2.0
dt: 0.01
mu: 0.7
initial_state:
  base_position: [0, 0, 0.320639819011]
  joints: {FL_HAA: 0, FL_HFE: 0.860763932766, FL_KFE: -1.57079633, FR_HAA: 0, FR_HFE: 0.860763932766, FR_KFE: -1.57079633}
initial_guess: balance
costs:
  regularization:
    base_position: [1000, 10, 1000]
    base_orientation: [1000, 1000, 1000]
    joint_position: 1
    base_linear_velocity: [10, 10, 10]
    base_angular_velocity: [10, 10, 10]
    joint_velocity: 0.1
  input: 1e-3
  references:
    - name: shifted left
      windows: [[0.7, 1.2]]
      base_displacement: [0, 0.05, 0]
      weights: {base_position: [0, 3000, 0]}
    - name: back
      windows: [[1.7, 2.0]]
      base_displacement: [0, 0, 0]
      weights: {base_position: [0, 3000, 0]}
solver:
  max_iterations: 200
