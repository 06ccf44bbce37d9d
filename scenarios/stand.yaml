# Standing still for 2 s on the regularization alone: the smallest problem any robot must solve
# (issue: any robot; the tests run it on 1 kg and 100 kg copies of ANYmal and on the humanoid).
# The guess holds the robot with the problem's own regulator at the start (initial_guess:
# balance), which holds a humanoid on its soles where the joint PD of gravity_compensation cannot.
# No lengths, so no length_unit. The start must be a pose the robot can stand in: Bolt's nominal
# (SRDF) pose has its centre of mass behind its two point feet (bolt_side_shift.yaml starts
# balanced).
robot: ../models/anymal/anymal.yaml
horizon: 2.0
dt: 0.01
mu: 0.7
initial_guess: balance
costs:
  regularization:
    base_position: [1000, 1000, 1000]
    base_orientation: [1000, 1000, 1000]
    joint_position: 1
    base_linear_velocity: [10, 10, 10]
    base_angular_velocity: [10, 10, 10]
    joint_velocity: 0.1
  input: 1e-3
solver:
  max_iterations: 100
