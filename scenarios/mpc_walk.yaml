# Walking under MPC (glissade mpc, docs/mpc.md): ANYmal stands for 0.4 s, then walks forward at
# the commanded 0.3 m/s (the commanded-velocity term in the heading frame) for the rest of the
# 6 s, replanned every 10 ms with one solver iteration on a 0.5 s horizon against MuJoCo. The
# heading is held by the yaw-rate command (the orientation regularization leaves yaw free, so the
# same costs also turn: mpc_turn.yaml). A push while walking:
#   glissade mpc scenarios/mpc_walk.yaml --set "mpc.disturbances=[{force: [0, 60, 0], start: 3.0, duration: 0.5}]"
robot: ../models/anymal/anymal.yaml
horizon: 0.5
dt: 0.01
mu: 0.7
initial_guess: gravity_compensation
costs:
  regularization:
    base_position: [0, 0, 1000]
    base_orientation: [1000, 1000, 0]
    joint_position: 1
    base_linear_velocity: [0, 0, 1]
    base_angular_velocity: [1, 1, 1]
    joint_velocity: 0.01
  input: 1e-3
  base_velocity:
    - {name: stand, weights: {linear: [200, 200, 10], angular: [10, 10, 50]}, windows: [[0.0, 0.4]]}
    - {name: forward, linear: [0.3, 0, 0], weights: {linear: [200, 200, 10], angular: [10, 10, 50]}, windows: [[0.4, 100]]}
  # Trot hints in absolute time, 0.6 s cycles from 0.4 s: each diagonal pair's feet are drawn
  # towards 8 cm above the ground in alternate 0.3 s windows (costs, not a contact schedule: when
  # and whether a foot leaves the ground is the contact model's).
  foot_heights:
    - {foot: LF, height: 0.08, weight: 1000, windows: [[0.4, 0.7], [1, 1.3], [1.6, 1.9], [2.2, 2.5], [2.8, 3.1], [3.4, 3.7], [4, 4.3], [4.6, 4.9], [5.2, 5.5], [5.8, 6.1], [6.4, 6.7]]}
    - {foot: RH, height: 0.08, weight: 1000, windows: [[0.4, 0.7], [1, 1.3], [1.6, 1.9], [2.2, 2.5], [2.8, 3.1], [3.4, 3.7], [4, 4.3], [4.6, 4.9], [5.2, 5.5], [5.8, 6.1], [6.4, 6.7]]}
    - {foot: RF, height: 0.08, weight: 1000, windows: [[0.7, 1], [1.3, 1.6], [1.9, 2.2], [2.5, 2.8], [3.1, 3.4], [3.7, 4], [4.3, 4.6], [4.9, 5.2], [5.5, 5.8], [6.1, 6.4], [6.7, 7]]}
    - {foot: LH, height: 0.08, weight: 1000, windows: [[0.7, 1], [1.3, 1.6], [1.9, 2.2], [2.5, 2.8], [3.1, 3.4], [3.7, 4], [4.3, 4.6], [4.9, 5.2], [5.5, 5.8], [6.1, 6.4], [6.7, 7]]}
solver:
  max_iterations: 100   # the first plan only; every update is one iteration
  threads: 1
mpc:
  update_period: 0.01
  plant_rate: 400
  duration: 6.0
