# MPC with a time-windowed term in absolute time (glissade mpc, docs/mpc.md): ANYmal stands, moves
# its base 8 cm to its left while the window [1.5, 2.5) s lasts, then stands at the start again.
# The window is a reference of the running cost like the gait hints of hinted_trot.yaml; the
# controller evaluates every update's knots at their absolute time, so the shift starts to be
# planned when the window enters the 0.5 s horizon (at 1.0 s) and is held until 2.5 s.
robot: ../models/anymal/anymal.yaml
horizon: 0.5
dt: 0.01
mu: 0.7
initial_guess: gravity_compensation
costs:
  regularization:
    base_position: [300, 300, 20000]
    base_orientation: [5000, 5000, 5000]
    joint_position: 1
    base_linear_velocity: [100, 100, 100]
    base_angular_velocity: [20, 20, 20]
    joint_velocity: 0.1
  input: 1e-3
  references:
    - name: shifted left
      windows: [[1.5, 2.5]]
      base_displacement: [0, 0.08, 0]
      weights: {base_position: [0, 3000, 0]}
solver:
  max_iterations: 100   # the first plan only; every update is one iteration
  threads: 1
mpc:
  update_period: 0.01
  plant_rate: 400
  duration: 5.0
