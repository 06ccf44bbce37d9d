glissade_add_test(NAME test_sim_mjcf SOURCES test_mjcf.cpp test_mujoco_state.cpp
  LIBS glissade_sim glissade_dynamics_fixture mujoco::mujoco)
# MuJoCo's collision detection on the generated ground against Terrain::query (slopes, boxes,
# heightfields, friction patches).
glissade_add_test(NAME test_sim_mujoco_terrain SOURCES test_mujoco_terrain.cpp LIBS glissade_sim mujoco::mujoco)
glissade_add_test(NAME test_sim_check_model SOURCES test_check_model.cpp
  LIBS glissade_sim glissade_dynamics_fixture nlohmann_json::nlohmann_json)

# Runs the built command-line tool.
glissade_add_cli_test(NAME test_sim_check_model_cli SOURCES test_check_model_cli.cpp
  LIBS nlohmann_json::nlohmann_json)

# Tracking (sim/tracking.hpp): the library, the `glissade track` command and Table I (the last two
# run the built tool; Table I optimizes the paper's scenarios, so it is an acceptance test).
glissade_add_test(NAME test_sim_tracking SOURCES test_tracking.cpp LIBS glissade_sim glissade_problem)
glissade_add_cli_test(NAME test_sim_track_cli SOURCES test_track_cli.cpp LIBS nlohmann_json::nlohmann_json)
glissade_add_cli_test(NAME test_sim_table1 SOURCES test_table1.cpp LIBS nlohmann_json::nlohmann_json
  LABELS acceptance TIMEOUT 3600)
# One scenario file on every shipped quadruped, and on 1 kg and 100 kg copies (acceptance).
glissade_add_cli_test(NAME test_sim_any_robot SOURCES test_any_robot.cpp LIBS nlohmann_json::nlohmann_json
  LABELS acceptance TIMEOUT 3600)
# Terrain scenarios planned and replayed in MuJoCo on the same terrain (acceptance).
glissade_add_cli_test(NAME test_sim_terrain_scenarios SOURCES test_terrain_scenarios.cpp LIBS nlohmann_json::nlohmann_json
  LABELS acceptance TIMEOUT 1800)
