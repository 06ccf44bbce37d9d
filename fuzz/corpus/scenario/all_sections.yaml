name: all_sections
robot: ../models/anymal/anymal.yaml
horizon: 0.05
dt: 0.01
mu: 0.5
contact: {c1: 8, c2: 20, c3: 10, drift_compensation: false, ground_height: 0.01, friction: coulomb,
          solver: {tolerance: 1e-10, max_iterations: 20}}
input_saturation: false
initial_state: {base_position: [0, 0, 0.5], base_yaw: 30, joints: {LF_HAA: 0.0},
                base_linear_velocity: [0.1, 0, 0], base_angular_velocity: [0, 0, 0.2], joint_velocities: {RH_KFE: 1}}
initial_guess: zero
costs:
  regularization: {base_position: [1, 1, 1], joint_position: {"*": 1, "*_HFE": 2, LF_KFE: 3}}
  input: {"LF_*": 1e-3, "*": 1e-4}
  goal: {base_displacement: [0.1, 0, 0], base_yaw: 10, weights: {base_orientation: [1, 1, 1], joint_velocity: 1}}
  references:
    - {name: ref, windows: [[0, 0.02]], joints: {LF_HFE: 1.0}, weight: 10, joint_velocity_weight: 1,
       base_displacement: [0, 0, 0.01], base_yaw: 5, weights: {base_position: [1, 1, 1]}}
  foot_heights:
    - {name: lift, contact: LF, height: 0.05, weight: 100, windows: [[0.01, 0.03]]}
  joint_limits: {weight: 10, margin: 0.1}
  torque_limits: {weight: 1, fraction: 0.9}
  base_velocity:
    - {name: walk, linear: [0.2, 0, 0], angular: [0, 0, 0.1], weights: {linear: [1, 1, 0], angular: [0, 0, 1]},
       windows: [[0, 0.05]]}
  foot_clearance: {clearance: 0.05, weight: 1, contacts: [LF, RH], windows: [[0, 0.05]]}
solver: {max_iterations: 5, threads: 1, cost_tolerance: 1e-6, expected_decrease_tolerance: 1e-9,
         regularization_initial: 1e-6, regularization_min: 1e-9, regularization_max: 1e9, line_search_trials: 5}
mpc:
  update_period: 0.01
  plant_rate: 400
  duration: 0.5
  disturbances: [{force: [0, 80, 0], start: 0.1, duration: 0.2}]
