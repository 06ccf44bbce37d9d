# Bolt walking under MPC (glissade mpc, docs/mpc.md): the point-footed biped stands for 0.8 s,
# then walks forward at the commanded 0.1 m/s for the rest of the 5 s, replanned every 10 ms with
# one solver iteration on a 1 s horizon against MuJoCo. The horizon is twice mpc_walk.yaml's: with
# 0.5 s, Bolt standing still under MPC (these costs without the step hints and the command) drifts
# backwards, its legs straightening, and falls at 1.83 s; with 1 s it stands. The costs are those
# of bolt_step.yaml (input weight 1) with the forward position left free and the
# commanded-velocity term.
robot: ../models/bolt/bolt.yaml
horizon: 1.0
dt: 0.01
mu: 0.7
initial_state:
  base_position: [0, 0, 0.320639819011]
  joints: {FL_HAA: 0, FL_HFE: 0.860763932766, FL_KFE: -1.57079633, FR_HAA: 0, FR_HFE: 0.860763932766, FR_KFE: -1.57079633}
initial_guess: balance
costs:
  regularization:
    base_position: [0, 10, 1000]
    base_orientation: [1000, 1000, 1000]
    joint_position: 1
    base_linear_velocity: [10, 10, 10]
    base_angular_velocity: [10, 10, 10]
    joint_velocity: 0.1
  input: 1
  base_velocity:
    - {name: forward, linear: [0.1, 0, 0], weights: {linear: [200, 0, 0], angular: [10, 10, 10]}, windows: [[0.8, 100]]}
  # Step hints in absolute time, 0.6 s cycles from 0.8 s: each foot is drawn 3 cm above the ground
  # in alternate 0.15 s windows (costs, not a contact schedule).
  foot_heights:
    - {name: right foot up, contact: FR, height: 0.03, weight: 30000, windows: [[0.8, 0.95], [1.4, 1.55], [2, 2.15], [2.6, 2.75], [3.2, 3.35], [3.8, 3.95], [4.4, 4.55], [5, 5.15], [5.6, 5.75]]}
    - {name: left foot up, contact: FL, height: 0.03, weight: 30000, windows: [[1.1, 1.25], [1.7, 1.85], [2.3, 2.45], [2.9, 3.05], [3.5, 3.65], [4.1, 4.25], [4.7, 4.85], [5.3, 5.45], [5.9, 6.05]]}
solver:
  max_iterations: 100   # the first plan only; every update is one iteration
  threads: 1
mpc:
  update_period: 0.01
  plant_rate: 400
  duration: 5.0
