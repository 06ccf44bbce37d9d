# The humanoid stands on its flat soles (four corner contacts each), squats 10 cm and stands up
# again in 2 s (issue: any robot). Nothing schedules the joints: references of the running cost
# on the base height, as the windows of hinted_trot.yaml: 10 cm down over [0.8, 1.2) s, back up
# over [1.7, 2.0] s; the vertical regularization of the base is weak so that they set the height.
# The initial guess holds the standing robot with the scenario's own regulator (initial_guess:
# balance); the joint PD of the gravity-compensating guess, one gain for every joint capped by the
# light arms and neck, cannot hold its legs.
robot: ../models/humanoid/humanoid.yaml
horizon: 2.0
dt: 0.01
mu: 0.7
initial_guess: balance
costs:
  regularization:
    base_position: [1000, 1000, 10]
    base_orientation: [1000, 1000, 1000]
    joint_position: 1
    base_linear_velocity: [10, 10, 10]
    base_angular_velocity: [10, 10, 10]
    joint_velocity: 0.1
  input: 1e-3
  references:
    - name: squatted
      windows: [[0.8, 1.2]]
      base_displacement: [0, 0, -0.10]
      weights: {base_position: [0, 0, 20000]}
    - name: standing
      windows: [[1.7, 2.0]]
      base_displacement: [0, 0, 0]
      weights: {base_position: [0, 0, 20000]}
solver:
  max_iterations: 200
