# Terrain (issue 14): walk 1 m across a heightfield of smooth +-4 cm bumps (terrain/rough.png,
# written by scripts/rough_terrain.py; flat where the robot starts, the bumps fading in from
# x = 0.3 m). No contact schedule and no foot placement: a commanded base velocity (stand still
# until 0.4 s, then 0.25 m/s forward, the commanded_walk terms), the swing-foot clearance term
# (4 cm above the terrain, whatever its height below the foot) and the 1 m goal.
robot: ../models/anymal/anymal.yaml
horizon: 4.4
dt: 0.01
mu: 0.7
terrain:
  heightfields:
    - {file: terrain/rough.png, origin: [-1.6, -1.6], size: [4.8, 3.2], height_range: [-0.04, 0.04]}
initial_guess: gravity_compensation
costs:
  regularization:
    base_position: [0, 0, 0]
    base_orientation: [10, 10, 10]
    joint_position: 1
    base_linear_velocity: [0, 0, 0.1]
    base_angular_velocity: [0.1, 0.1, 0.1]
    joint_velocity: 0.01
  input: 1e-3
  base_velocity:
    - {name: stand, weights: {linear: [200, 200, 10], angular: [10, 10, 50]}, windows: [[0.0, 0.4]]}
    - {name: forward, linear: [0.25, 0, 0], weights: {linear: [200, 200, 10], angular: [10, 10, 50]},
       windows: [[0.4, 4.4]]}
  foot_clearance: {clearance: 0.04, weight: 3e4}
  goal:
    base_displacement: [1.0, 0, 0]
    weights:
      base_position: [50000, 50000, 50000]
      base_orientation: [500, 500, 500]
      base_linear_velocity: [50, 50, 50]
      base_angular_velocity: [50, 50, 50]
solver:
  max_iterations: 300
