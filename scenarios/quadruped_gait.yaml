# The emerging gait of any quadruped (issue: any robot): the goal one leg length ahead in 2 s, no
# contact schedule, and every weight in the robot's units (weight_unit: robot; lengths in leg
# lengths L, linear velocities in sqrt(g L), angular and joint velocities in sqrt(g / L), torques
# in m g L), so the same file poses a similar problem to a 2.5 kg and a 30 kg robot. The weights
# are emerging_gait.yaml's for ANYmal converted to its robot units and rounded to two digits
# (e.g. input 1e-3 / (N m)^2 times (m g L)^2 = (145.9 N m)^2 gives 21). The same file runs on
# every shipped quadruped:
#   glissade optimize scenarios/quadruped_gait.yaml --set robot=../models/solo12/solo12.yaml --out out/gait_solo12
robot: ../models/anymal/anymal.yaml
horizon: 2.0
dt: 0.01
mu: 0.7
initial_guess: gravity_compensation
length_unit: leg_length
weight_unit: robot
costs:
  regularization:
    base_position: [0, 0, 2.4]
    base_orientation: [10, 10, 10]
    joint_position: 1
    base_linear_velocity: [0.48, 0.48, 0.48]
    base_angular_velocity: [2, 2, 2]
    joint_velocity: 0.2
  input: 21
  goal:
    base_displacement: [1, 0, 0]
    weights:
      base_position: [12000, 12000, 12000]
      base_orientation: [500, 500, 500]
      base_linear_velocity: [240, 240, 240]
      base_angular_velocity: [1000, 1000, 1000]
solver:
  max_iterations: 300
