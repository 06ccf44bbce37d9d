# Bolt, the point-footed biped, stands, takes one step with its right foot (3 cm up over
# [0.9, 1.05] s, a foot-height cost, not a contact schedule) and stands again, in 2 s (issue: any
# robot). The start and the regularization are bolt_side_shift.yaml's; the input weight is 1
# instead of its 1e-3. With torques almost free the optimizer's step exploits the 10 ms
# discretization: torques near the 2.7 N m limit that change sign from knot to knot, which MuJoCo
# does not reproduce (the policy replay of that plan falls at 0.97 s, 0.08 s after the lift-off).
# At weight 1 the plan loads the left foot, lifts the right one and sets it down 0.13 s later;
# MuJoCo replays that step.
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
  input: 1
  foot_heights:
    - {name: right foot up, contact: FR, height: 0.03, weight: 30000, windows: [[0.9, 1.05]]}
solver:
  max_iterations: 300
